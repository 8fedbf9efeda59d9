#include "engine/scene/setup.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/core/input_error.hpp"
#include "engine/scene/tissue_layout.hpp"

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

// A tissue's fluid particles in all: geometry.fluid_particles' own upper bound (engine/scene/core_tables.cpp).
constexpr long long kMaxTissueFluidParticles = 1000000;

// Whether the scene's cells are rounded hexagons (a tissue); refuses a tissue the outline cannot build.
bool isRoundedHexagon(const Scene& scene) {
    const ParamSet& t = scene.table("tissue");
    const ParamSet& g = scene.table("geometry");
    const bool hexagonal = t.choice("outline") == "rounded_hexagon";
    if (!hexagonal && t.integer("rings") > 0)
        throw InputError(scene.where("tissue", "rings") + ": more than one cell needs tissue.outline = " +
                         "\"rounded_hexagon\" (circles do not share walls)");
    if (!hexagonal) return false;
    if (g.integer("wall_beads") % 6 != 0)
        throw InputError(scene.where("geometry", "wall_beads") + ": a rounded-hexagon outline needs a multiple " +
                         "of 6 beads (each flat holds the same beads, facing its neighbour's), got " +
                         std::to_string(g.integer("wall_beads")));
    // geometry.* is per cell: a tissue's particle count is the cell's times the cells, held to the cell's own
    // upper bound so memory and set-up stay within what one cell may ask for.
    const long long rings = t.integer("rings"), cells = 1 + 3 * rings * (rings + 1);
    if (static_cast<long long>(g.integer("fluid_particles")) * cells > kMaxTissueFluidParticles)
        throw InputError(scene.where("geometry", "fluid_particles") + ": " + std::to_string(g.integer("fluid_particles")) +
                         " per cell in " + std::to_string(cells) + " cells exceeds " +
                         std::to_string(kMaxTissueFluidParticles) + " fluid particles in all; expected at most " +
                         std::to_string(kMaxTissueFluidParticles / cells) + " per cell");
    if (g.real("fluid_mass_fraction") < 1.0 || g.integer("wall_mode") > 0)
        throw InputError(scene.where("tissue", "outline") + ": a rounded-hexagon outline starts fresh and unperturbed " +
                         "(geometry.fluid_mass_fraction = 1, geometry.wall_mode = 0)");
    return true;
}

RoundedHexagon cellOutline(const Scene& scene, double perimeter_m) {
    RoundedHexagon h{perimeter_m, scene.table("tissue").real("corner_radius_m")};
    if (!(h.flat_m() > 0)) {
        std::ostringstream o;
        o << scene.where("tissue", "corner_radius_m") << ": " << h.corner_m << " m leaves no flat on a wall of "
          << perimeter_m << " m; expected below " << perimeter_m / (2.0 * std::numbers::pi) << " m";
        throw InputError(o.str());
    }
    return h;
}

}  // namespace

World buildWorld(const Scene& scene) {
    const ParamSet& g = scene.table("geometry");
    const ParamSet& num = scene.table("numerics");
    World w;
    w.height_m = g.real("height_m");
    w.rest_density_kg_m3 = g.real("rest_density_kg_m3");
    w.wall_thickness_m = g.real("wall_thickness_m");
    w.lamella_thickness_m = scene.table("tissue").real("lamella_thickness_m");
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
    const bool hexagonal = isRoundedHexagon(scene);
    std::vector<Point> centres{{0.0, 0.0}};
    if (hexagonal) {
        // Every cell's ring has the single cell's wall length N_w l0 (TISSUE §T1), at rest in the outline.
        const RoundedHexagon outline = cellOutline(scene, static_cast<double>(nw) * chord);
        const double gap_m = w.wall_thickness_m + scene.table("tissue").real("lamella_thickness_m");
        centres = hexagonalCentres(static_cast<int>(scene.table("tissue").integer("rings")),
                                   2.0 * outline.apothem_m() + gap_m);
        const int rings = static_cast<int>(scene.table("tissue").integer("rings"));
        for (std::size_t c = 0; c < centres.size(); ++c)  // ring r holds cells 3r(r-1)+1 .. 3r(r+1)
            w.cell_surface.push_back(c + 1 > static_cast<std::size_t>(3 * rings * (rings - 1) + 1) || rings == 0 ? 1 : 0);
        const auto ring = outline.beads(nw);
        std::vector<std::uint32_t> starts;
        for (const auto& [cx, cy] : centres) {
            starts.push_back(static_cast<std::uint32_t>(wall.x.size()));
            for (const auto& [x, y] : ring) {
                wall.x.push_back(cx + x);
                wall.y.push_back(cy + y);
            }
        }
        starts.push_back(static_cast<std::uint32_t>(wall.x.size()));
        wall.setRings(starts);
    } else if (phi < 1.0 && wave > 0) {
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
    const std::size_t beads = wall.x.size();
    for (auto* v : {&wall.vx, &wall.vy, &wall.vx_pred, &wall.vy_pred, &wall.fx, &wall.fy, &wall.ax_prev, &wall.ay_prev,
                    &wall.tension_N})
        v->assign(beads, 0.0);
    wall.rest_length_m.assign(beads, chord);
    if (hexagonal)  // stress-free in the outline: each element's rest length is its length there
        for (std::size_t k = 0; k < beads; ++k)
            wall.rest_length_m[k] = std::hypot(wall.x[wall.next(k)] - wall.x[k], wall.y[wall.next(k)] - wall.y[k]);

    const std::size_t nf = static_cast<std::size_t>(g.integer("fluid_particles"));
    const double clearance = g.real("fluid_clearance_ratio");
    const double given = g.real("fluid_spacing_m");
    // With phi < 1 the same lattice is scaled by sqrt(phi): the same count, at rho0, in the disc R sqrt(phi).
    double spacing = (given > 0 ? given : (nf > 0 ? latticeSpacingFor(nf, radius, clearance) : 0.0)) * std::sqrt(phi);
    auto& f = w.fluid;
    if (hexagonal && spacing > 0) {
        // The single cell's lattice about each centre, kept clearance * Delta inside the outline; the cells'
        // particles one after the other, each cell row by row.
        const RoundedHexagon outline = cellOutline(scene, static_cast<double>(nw) * chord);
        const double inset = clearance * spacing;
        const int n = static_cast<int>(std::ceil(outline.apothem_m() * 2.0 / std::sqrt(3.0) / spacing)) + 1;
        std::vector<std::uint32_t> starts;
        for (const auto& [cx, cy] : centres) {
            starts.push_back(static_cast<std::uint32_t>(f.x.size()));
            for (int j = -n; j < n; ++j)
                for (int i = -n; i < n; ++i) {
                    const double x = (i + 0.5) * spacing, y = (j + 0.5) * spacing;
                    if (outline.contains(x, y, inset)) {
                        f.x.push_back(cx + x);
                        f.y.push_back(cy + y);
                    }
                }
        }
        starts.push_back(static_cast<std::uint32_t>(f.x.size()));
        f.setCells(starts);
    } else if (spacing > 0 && (nf > 0 || given > 0)) {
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
