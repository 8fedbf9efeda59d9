// render_bench: what exporting a frame costs, on this machine (OSMesa llvmpipe, no GPU).
// Prints, for a 500-particle snapshot, the median over repeated frames of
//   draw   = draw-list build + GL submission + glFinish
//   read   = multisample resolve + glReadPixels + row flip
//   encode = PNG encoding of the frame with stb and with libpng (what PngWriterQueue moves off the simulation
//            thread), alternated, and the H.264 encoding cost per frame (VideoWriter)
// at 1024² and 2048². Usage: render_bench [frames_per_size=15]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/video_writer.hpp"

namespace {

// A 75 µm cell: 100 wall beads, 500 particles on a hexagonal lattice inside, a pressure gradient.
cellsim::Snapshot benchSnapshot() {
    cellsim::Snapshot s;
    s.scene_name = "render_bench";
    s.time_s = 1.25e-4;
    s.turgor_Pa = 4.5e5;
    s.moisture_ratio = 0.87;
    const double radius = 75e-6, pi = std::acos(-1.0);
    for (int k = 0; k < 100; ++k) {
        s.wall_x_m.push_back(radius * std::cos(2 * pi * k / 100));
        s.wall_y_m.push_back(radius * std::sin(2 * pi * k / 100));
        s.wall_tension_N.push_back(1e-6);
    }
    // 500 lattice sites inside r < 0.93 R need a spacing of ~ R * 0.93 * sqrt(pi * 0.866 / 500).
    const double spacing = 0.93 * radius * std::sqrt(pi * std::sqrt(3.0) / 2.0 / 500.0);
    s.smoothing_length_m = 1.2 * spacing;
    for (int row = -100; row <= 100 && s.fluid_x_m.size() < 500; ++row) {
        for (int col = -100; col <= 100 && s.fluid_x_m.size() < 500; ++col) {
            const double x = (col + 0.5 * (row & 1)) * spacing, y = row * spacing * std::sqrt(3.0) / 2.0;
            if (std::hypot(x, y) > 0.93 * radius) continue;
            s.fluid_x_m.push_back(x);
            s.fluid_y_m.push_back(y);
            s.fluid_vx_m_s.push_back(0.0);
            s.fluid_vy_m_s.push_back(0.0);
            s.fluid_pressure_Pa.push_back(4.5e5 + 2e4 * y / radius);
            s.fluid_density_kg_m3.push_back(1000.0);
            s.fluid_mass_kg.push_back(1000.0 * spacing * spacing * spacing);
        }
    }
    return s;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void benchmark(cellsim::render::HeadlessRenderer& renderer, const cellsim::Snapshot& snapshot, int frames,
               bool encode_png) {
    for (int size : {1024, 2048}) {
        cellsim::render::RenderOptions options;
        options.width_px = size;
        options.height_px = size;
        renderer.renderRGBA(snapshot, options);  // warm-up: atlases, framebuffers, shader JIT
        std::vector<double> draw, read, total, encode;
        std::vector<std::uint8_t> rgba;
        for (int i = 0; i < frames; ++i) {
            const auto start = std::chrono::steady_clock::now();
            rgba = renderer.renderRGBA(snapshot, options);
            total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            draw.push_back(renderer.lastTiming().draw_ms);
            read.push_back(renderer.lastTiming().readback_ms);
        }
        std::printf("  %4dx%-4d %dx MSAA  frame %6.1f ms  (draw+glFinish %5.1f ms, readback %5.1f ms)", size, size,
                    renderer.msaaSamples(), median(total), median(draw), median(read));
        if (encode_png) {
            // The two PNG encoders alternated frame by frame, so a drift of the machine's speed hits both.
            std::vector<double> stb, fast, video;
            std::size_t stb_bytes = 0, fast_bytes = 0;
            for (int i = 0; i < std::max(3, frames / 3); ++i) {
                for (auto encoder : {cellsim::render::PngEncoder::Stb, cellsim::render::PngEncoder::Libpng}) {
                    const auto start = std::chrono::steady_clock::now();
                    const std::vector<std::uint8_t> png = cellsim::render::encodePng(size, size, rgba, encoder);
                    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                    (encoder == cellsim::render::PngEncoder::Stb ? stb : fast).push_back(ms);
                    (encoder == cellsim::render::PngEncoder::Stb ? stb_bytes : fast_bytes) = png.size();
                }
            }
            // H.264: the cost per frame of a 2 s clip of this frame, encoder set up and flush included.
            {
                const std::string path = "/tmp/render_bench_" + std::to_string(size) + ".mp4";
                const int n = 2 * 25;
                const auto start = std::chrono::steady_clock::now();
                cellsim::render::VideoWriter writer(path, cellsim::render::VideoSettings{size, size, 25, 20});
                for (int i = 0; i < n; ++i) writer.addFrame(rgba);
                writer.finish();
                video.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / n);
                std::remove(path.c_str());
            }
            std::printf("\n             PNG encode: stb %6.1f ms (%zu kB), libpng %6.1f ms (%zu kB); H.264 %5.1f ms/frame",
                        median(stb), stb_bytes / 1024, median(fast), fast_bytes / 1024, median(video));
        }
        std::printf("\n");
    }
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
    const cellsim::Snapshot snapshot = benchSnapshot();
    cellsim::render::HeadlessRenderer renderer;  // the default: no multisampling (anti-aliased in the shaders)
    std::printf("render_bench: %zu particles, %zu beads, %s, %d frames per size (medians)\n",
                snapshot.fluid_x_m.size(), snapshot.wall_x_m.size(), renderer.glRenderer().c_str(), frames);
    benchmark(renderer, snapshot, frames, true);
    cellsim::render::HeadlessRenderer multisampled(4);  // for comparison: what 4x multisampling costs
    benchmark(multisampled, snapshot, frames, false);
    return 0;
}
