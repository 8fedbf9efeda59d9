#pragma once
// Hand-made snapshots and pixel-measuring helpers shared by the renderer tests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/colour.hpp"
#include "render/image.hpp"

namespace cellsim::render::test {

inline constexpr double k_pi = 3.14159265358979323846;

// A circular wall of `beads` beads (bead 0 on the +x axis, so beads also sit on the ±x and ±y
// axes when beads is a multiple of 4), radius radius_m, centred at (cx, cy), no fluid.
inline Snapshot ringSnapshot(double radius_m = 75e-6, int beads = 100, double cx = 0.0, double cy = 0.0) {
    Snapshot s;
    s.scene_name = "test ring";
    s.time_s = 12.5e-6;
    s.turgor_Pa = 3.25e5;
    s.moisture_ratio = 0.912;
    for (int k = 0; k < beads; ++k) {
        s.wall_x_m.push_back(cx + radius_m * std::cos(2.0 * k_pi * k / beads));
        s.wall_y_m.push_back(cy + radius_m * std::sin(2.0 * k_pi * k / beads));
        s.wall_tension_N.push_back(1e-6);
    }
    return s;
}

inline void addParticle(Snapshot& s, double x_m, double y_m, double pressure_Pa, double density = 1000.0,
                        double vx = 0.0, double vy = 0.0, double mass = 1e-15) {
    s.fluid_x_m.push_back(x_m);
    s.fluid_y_m.push_back(y_m);
    s.fluid_vx_m_s.push_back(vx);
    s.fluid_vy_m_s.push_back(vy);
    s.fluid_pressure_Pa.push_back(pressure_Pa);
    s.fluid_density_kg_m3.push_back(density);
    s.fluid_mass_kg.push_back(mass);
}

inline Rgb8 pixelAt(const RgbaImage& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

inline int maxChannelDifference(Rgb8 a, Rgb8 b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

inline std::string describe(Rgb8 c) {
    char text[32];  // snprintf: GCC 12 warns falsely (-Wrestrict) on "(" + std::to_string(...)
    std::snprintf(text, sizeof text, "(%d, %d, %d)", c.r, c.g, c.b);
    return text;
}

// How much of the pixel the wall band covers, from the green channel blended between
// background (0) and wall (1) colours.
inline double wallCoverage(const RgbaImage& image, int x, int y, Rgb8 background, Rgb8 wall) {
    const double g = image.pixel(x, y)[1];
    return (background.g - g) / static_cast<double>(background.g - wall.g);
}

// Walks from (x0, y) towards x_towards along one row and returns the coverage-weighted centre
// [px, continuous] and the total coverage (= band width in px) of the first run of pixels the
// wall covers. Sub-pixel: the coverage of the anti-aliased edge pixels is counted, not thresholded.
struct BandCrossing {
    double centre_px = -1.0;
    double width_px = 0.0;
};
inline BandCrossing crossBandAlongRow(const RgbaImage& image, int y, int x0, int x_towards, Rgb8 background,
                                      Rgb8 wall) {
    const int step = x_towards > x0 ? 1 : -1;
    BandCrossing crossing;
    double weighted = 0.0;
    bool inside = false;
    for (int x = x0; x != x_towards; x += step) {
        const double c = wallCoverage(image, x, y, background, wall);
        if (c > 0.02) {
            inside = true;
            weighted += c * (x + 0.5);
            crossing.width_px += c;
        } else if (inside) {
            break;
        }
    }
    if (crossing.width_px > 0.0) crossing.centre_px = weighted / crossing.width_px;
    return crossing;
}

// Same along a column.
inline BandCrossing crossBandAlongColumn(const RgbaImage& image, int x, int y0, int y_towards, Rgb8 background,
                                         Rgb8 wall) {
    const int step = y_towards > y0 ? 1 : -1;
    BandCrossing crossing;
    double weighted = 0.0;
    bool inside = false;
    for (int y = y0; y != y_towards; y += step) {
        const double c = wallCoverage(image, x, y, background, wall);
        if (c > 0.02) {
            inside = true;
            weighted += c * (y + 0.5);
            crossing.width_px += c;
        } else if (inside) {
            break;
        }
    }
    if (crossing.width_px > 0.0) crossing.centre_px = weighted / crossing.width_px;
    return crossing;
}

}  // namespace cellsim::render::test
