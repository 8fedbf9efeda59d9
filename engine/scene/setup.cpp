#include "engine/scene/setup.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim {

std::size_t latticeCount(double d, double limit_m) {
    if (limit_m <= 0) return 0;
    const int n = static_cast<int>(std::ceil(limit_m / d)) + 1;
    std::size_t count = 0;
    for (int i = -n; i < n; ++i)
        for (int j = -n; j < n; ++j) {
            const double x = (i + 0.5) * d, y = (j + 0.5) * d;
            if (x * x + y * y <= limit_m * limit_m) ++count;
        }
    return count;
}

double latticeSpacingFor(std::size_t n, double radius_m, double clearance) {
    // Bisection on the boundary count(Delta) >= n; lo always satisfies it, hi never does.
    double lo = radius_m * 1e-4, hi = 2.0 * radius_m;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * radius_m; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (latticeCount(mid, radius_m - clearance * mid) >= n) lo = mid;
        else hi = mid;
    }
    return lo;
}

namespace {

// Beads on the closed curve r(theta) = r_mean + a sin(n theta), at equal arc length.
std::vector<std::pair<double, double>> wavyRing(double r_mean, double a, int n, std::size_t beads) {
    const int samples = 20000;
    std::vector<double> x(samples + 1), y(samples + 1), s(samples + 1, 0.0);
    for (int i = 0; i <= samples; ++i) {
        const double th = 2.0 * std::numbers::pi * i / samples;
        const double r = r_mean + a * std::sin(n * th);
        x[i] = r * std::cos(th);
        y[i] = r * std::sin(th);
        if (i > 0) s[i] = s[i - 1] + std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
    }
    std::vector<std::pair<double, double>> out;
    std::size_t j = 0;
    for (std::size_t k = 0; k < beads; ++k) {
        const double target = s[samples] * static_cast<double>(k) / static_cast<double>(beads);
        while (j + 1 < static_cast<std::size_t>(samples) && s[j + 1] < target) ++j;
        const double t = (target - s[j]) / (s[j + 1] - s[j]);
        out.emplace_back(x[j] + t * (x[j + 1] - x[j]), y[j] + t * (y[j + 1] - y[j]));
    }
    return out;
}

// Perimeter of the bead polygon of wavyRing.
double wavyPerimeter(double r_mean, double a, int n, std::size_t beads) {
    const auto p = wavyRing(r_mean, a, n, beads);
    double l = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const auto& q = p[(k + 1) % p.size()];
        l += std::hypot(q.first - p[k].first, q.second - p[k].second);
    }
    return l;
}

}  // namespace

World buildWorld(const Scene& scene) {
    const ParamSet& g = scene.table("geometry");
    const ParamSet& num = scene.table("numerics");
    World w;
    w.height_m = g.real("height_m");
    w.rest_density_kg_m3 = g.real("rest_density_kg_m3");
    w.wall_thickness_m = g.real("wall_thickness_m");
    w.dt_s = num.real("dt_s");
    w.dt_prev_s = w.dt_s;
    w.kernel = kernelFromName(num.choice("kernel"));

    const double radius = g.real("cell_radius_m");
    const std::size_t nw = static_cast<std::size_t>(g.integer("wall_beads"));
    const int mode = g.integer("wall_mode");
    const double amp = g.real("wall_mode_amplitude");
    auto& wall = w.wall;
    wall.bead_mass_kg = g.real("wall_mass_kg") / static_cast<double>(nw);
    wall.fixed = g.boolean("wall_fixed");
    // Rest length = chord of the regular polygon on R_w (MODEL §0.4 P6: 4.7116 um for 100 beads on 75 um).
    const double chord = 2.0 * radius * std::sin(std::numbers::pi / static_cast<double>(nw));
    const double phi = g.real("fluid_mass_fraction");
    const int wave = g.integer("wall_wave_mode");
    if (phi < 1.0 && wave > 0) {
        // The wall at its fresh rest perimeter N l0, warped around the reduced fluid: bisect the amplitude.
        const double r_mean = radius * std::sqrt(phi), target = static_cast<double>(nw) * chord;
        double lo = 0, hi = r_mean;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (wavyPerimeter(r_mean, mid, wave, nw) < target ? lo : hi) = mid;
        }
        for (const auto& [x, y] : wavyRing(r_mean, 0.5 * (lo + hi), wave, nw)) {
            wall.x.push_back(x);
            wall.y.push_back(y);
        }
    } else {
        for (std::size_t k = 0; k < nw; ++k) {
            const double th = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(nw);
            const double r = radius * (1.0 + (mode > 0 ? amp * std::cos(mode * th) : 0.0));
            wall.x.push_back(r * std::cos(th));
            wall.y.push_back(r * std::sin(th));
        }
    }
    wall.vx.assign(nw, 0.0);
    wall.vy.assign(nw, 0.0);
    wall.vx_pred.assign(nw, 0.0);
    wall.vy_pred.assign(nw, 0.0);
    wall.fx.assign(nw, 0.0);
    wall.fy.assign(nw, 0.0);
    wall.ax_prev.assign(nw, 0.0);
    wall.ay_prev.assign(nw, 0.0);
    wall.rest_length_m.assign(nw, chord);
    wall.tension_N.assign(nw, 0.0);

    const std::size_t nf = static_cast<std::size_t>(g.integer("fluid_particles"));
    const double clearance = g.real("fluid_clearance_ratio");
    const double given = g.real("fluid_spacing_m");
    // With phi < 1 the same lattice is scaled by sqrt(phi): the same count, at rho0, in the disc R sqrt(phi).
    double spacing = (given > 0 ? given : (nf > 0 ? latticeSpacingFor(nf, radius, clearance) : 0.0)) * std::sqrt(phi);
    auto& f = w.fluid;
    if (spacing > 0 && (nf > 0 || given > 0)) {
        // Keep the lattice inside the innermost wall point when the wall starts perturbed.
        double limit = radius * std::sqrt(phi) * (1.0 - (mode > 0 ? amp : 0.0)) - clearance * spacing;
        if (phi < 1.0 && wave > 0) {
            double inner = radius;
            for (std::size_t k = 0; k < nw; ++k) inner = std::min(inner, std::hypot(wall.x[k], wall.y[k]));
            limit = std::min(radius * std::sqrt(phi) - clearance * spacing, inner - 0.5 * spacing - 3e-6);
        }
        // The lattice's count is about pi (limit / spacing)^2: refuse a spacing that would seed more particles
        // than geometry.fluid_particles allows (and a ratio that overflows the index).
        const double max_particles = 1e6;  // the range of geometry.fluid_particles (core_tables.cpp)
        const double seeded = std::numbers::pi * (limit / spacing) * (limit / spacing);
        if (given > 0 && !(seeded <= max_particles)) {
            std::ostringstream o;
            o.precision(3);
            o << scene.where("geometry", "fluid_spacing_m") << ": " << given << " m would seed ";
            if (std::isfinite(seeded)) o << "about " << seeded << " fluid particles, ";
            o << "more than " << max_particles << " fluid particles" << "; expected a spacing of at least "
              << std::sqrt(std::numbers::pi / max_particles) * limit / std::sqrt(phi) << " m (or 0: from fluid_particles)";
            throw InputError(o.str());
        }
        const int n = static_cast<int>(std::ceil(limit / spacing)) + 1;
        for (int j = -n; j < n; ++j)
            for (int i = -n; i < n; ++i) {
                const double x = (i + 0.5) * spacing, y = (j + 0.5) * spacing;
                if (x * x + y * y <= limit * limit) {
                    f.x.push_back(x);
                    f.y.push_back(y);
                }
            }
    }
    const std::size_t n = f.x.size();
    // Initial density exactly rho0 so that the initial turgor is 0 (MODEL §1.4); m = rho0 Delta^2 H.
    const double m = w.rest_density_kg_m3 * spacing * spacing * w.height_m;
    f.vx.assign(n, 0.0);
    f.vy.assign(n, 0.0);
    f.vx_pred.assign(n, 0.0);
    f.vy_pred.assign(n, 0.0);
    f.rho.assign(n, w.rest_density_kg_m3);
    f.rho_pred.assign(n, w.rest_density_kg_m3);
    f.drho.assign(n, 0.0);
    f.drho_prev.assign(n, 0.0);
    f.mass.assign(n, m);
    f.pressure.assign(n, 0.0);
    f.fx.assign(n, 0.0);
    f.fy.assign(n, 0.0);
    f.ax_prev.assign(n, 0.0);
    f.ay_prev.assign(n, 0.0);
    f.near_wall.assign(n, 0);
    w.fluid_spacing_m = spacing;
    w.smoothing_length_m = g.real("smoothing_ratio") * spacing;
    w.initial_fluid_mass_kg = w.fluidMass();
    return w;
}

}  // namespace cellsim
