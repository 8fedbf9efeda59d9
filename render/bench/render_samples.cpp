// render_samples: writes example frames for eyeballing the renderer (no display needed).
//   render_samples [output_dir=/tmp]
// -> render_sample_1024.png, render_sample_2048.png, render_sample_side_by_side.png,
//    render_sample_speed_beads_1280x800.png, render_sample_diverging_640x480.png
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/snapshot.hpp"
#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/side_by_side.hpp"

namespace {

constexpr double k_pi = 3.14159265358979323846;

// A cell of nominal radius radius_m whose wall wobbles with `lobes` lobes of relative depth
// `wobble` (a drying cell buckles), filled with particles on a hexagonal lattice; pressure rises
// towards the wall and a few particles and beads are flagged.
cellsim::Snapshot sampleCell(const std::string& name, double radius_m, int lobes, double wobble, double turgor_Pa,
                             double time_s, double moisture) {
    cellsim::Snapshot s;
    s.scene_name = name;
    s.time_s = time_s;
    s.turgor_Pa = turgor_Pa;
    s.moisture_ratio = moisture;
    const int beads = 120;
    auto wallRadius = [&](double angle) { return radius_m * (1.0 + wobble * std::cos(lobes * angle)); };
    for (int k = 0; k < beads; ++k) {
        const double a = 2.0 * k_pi * k / beads;
        s.wall_x_m.push_back(wallRadius(a) * std::cos(a));
        s.wall_y_m.push_back(wallRadius(a) * std::sin(a));
        s.wall_tension_N.push_back(1e-6);
    }
    const double spacing = 4e-6;
    s.smoothing_length_m = 1.2 * spacing;
    for (int row = -40; row <= 40; ++row) {
        for (int col = -40; col <= 40; ++col) {
            const double x = (col + 0.5 * (row & 1)) * spacing, y = row * spacing * std::sqrt(3.0) / 2.0;
            const double r = std::hypot(x, y), a = std::atan2(y, x);
            if (r > wallRadius(a) - 0.5 * s.wall_thickness_m - 0.6 * spacing) continue;
            s.fluid_x_m.push_back(x);
            s.fluid_y_m.push_back(y);
            s.fluid_vx_m_s.push_back(1e-3 * -y / radius_m);
            s.fluid_vy_m_s.push_back(1e-3 * x / radius_m);
            s.fluid_pressure_Pa.push_back(turgor_Pa * (0.9 + 0.2 * (r / radius_m) * (r / radius_m)));
            s.fluid_density_kg_m3.push_back(1000.0 + 0.5 * r / radius_m);
            s.fluid_mass_kg.push_back(1000.0 * spacing * spacing * 10e-6);
        }
    }
    s.flagged_fluid = {static_cast<std::uint32_t>(s.fluid_x_m.size() / 3)};
    s.flagged_wall = {7};
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path dir = argc > 1 ? argv[1] : "/tmp";
    cellsim::render::HeadlessRenderer renderer;
    const cellsim::Snapshot fresh = sampleCell("onion epidermis, fresh", 75e-6, 5, 0.02, 4.5e5, 0.0, 1.0);
    const cellsim::Snapshot dried = sampleCell("onion epidermis, dried", 55e-6, 5, 0.12, 1.2e5, 2.5e-3, 0.62);

    for (int size : {1024, 2048}) {
        cellsim::render::RenderOptions options;
        options.width_px = options.height_px = size;
        const auto path = dir / ("render_sample_" + std::to_string(size) + ".png");
        cellsim::render::writePngAtomic(path, size, size, renderer.renderRGBA(fresh, options));
        std::printf("%s\n", path.c_str());
    }
    cellsim::render::RenderOptions options;
    options.width_px = options.height_px = 1024;
    const cellsim::render::RgbaImage figure = cellsim::render::renderSideBySide(renderer, fresh, dried, options);
    const auto figure_path = dir / "render_sample_side_by_side.png";
    cellsim::render::writePngAtomic(figure_path, figure.width_px, figure.height_px, figure.rgba);
    std::printf("%s\n", figure_path.c_str());

    options.field = cellsim::render::Field::Speed;
    options.show_beads = true;
    options.width_px = 1280;
    options.height_px = 800;
    const auto speed_path = dir / "render_sample_speed_beads_1280x800.png";
    cellsim::render::writePngAtomic(speed_path, 1280, 800, renderer.renderRGBA(dried, options));
    std::printf("%s\n", speed_path.c_str());

    // Diverging map for a partly tensile fluid, small frame, unhealthy warning.
    cellsim::Snapshot tensile = dried;
    for (std::size_t i = 0; i < tensile.fluid_x_m.size(); ++i) {
        tensile.fluid_pressure_Pa[i] = 2e4 * tensile.fluid_x_m[i] / 55e-6;  // -20 .. +20 kPa across the cell
    }
    tensile.healthy = false;
    tensile.health_message = "density ratio out of range";
    options = {};
    options.colour_map = cellsim::render::ColourMapKind::BlueWhiteRed;
    options.width_px = 640;
    options.height_px = 480;
    const auto diverging_path = dir / "render_sample_diverging_640x480.png";
    cellsim::render::writePngAtomic(diverging_path, 640, 480, renderer.renderRGBA(tensile, options));
    std::printf("%s\n", diverging_path.c_str());
    return 0;
}
