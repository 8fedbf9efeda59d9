#include "engine/run/health.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/cell_view.hpp"
#include "engine/core/geometry.hpp"
#include "engine/core/shape_metrics.hpp"

namespace cellsim {

const char* monitorName(Monitor m) {
    switch (m) {
    case Monitor::Finite: return "finite";
    case Monitor::Speed: return "speed";
    case Monitor::DensityLow: return "density_low";
    case Monitor::DensityHigh: return "density_high";
    case Monitor::BondStretch: return "bond_stretch";
    case Monitor::SelfIntersection: return "wall_self_intersection";
    case Monitor::FluidOutside: return "fluid_outside";
    case Monitor::WaterBalance: return "water_balance";
    case Monitor::WallPetals: return "wall_petals";
    case Monitor::FluidVoids: return "fluid_voids";
    case Monitor::Count: break;
    }
    return "?";
}

HealthLimits HealthLimits::fromTable(const ParamSet& t, double c0) {
    HealthLimits l;
    l.max_mach = t.real("max_mach");
    l.density_ratio_min = t.real("density_ratio_min");
    l.density_ratio_max = t.real("density_ratio_max");
    l.max_bond_stretch = t.real("max_bond_stretch");
    l.max_water_balance = t.real("max_water_balance");
    l.min_lobe_particles = static_cast<int>(t.integer("min_lobe_particles"));
    l.max_void_fraction = t.real("max_void_fraction");
    l.shape_check_interval = static_cast<int>(t.integer("shape_check_interval"));
    l.sound_speed_m_s = c0;
    return l;
}

namespace {

std::string listOf(const std::vector<std::uint32_t>& v, const char* kind) {
    std::ostringstream o;
    o << v.size() << " " << kind << (v.size() == 1 ? "" : "s") << " (";
    for (std::size_t i = 0; i < std::min<std::size_t>(v.size(), 8); ++i) o << (i ? ", " : "") << v[i];
    if (v.size() > 8) o << ", ...";
    o << ")";
    return o.str();
}

}  // namespace

namespace {

// A tissue is healthy when every cell is, each checked as a cell of its own (its fluid inside its own ring:
// none in a neighbour) with the tissue's water balance; the margins are the worst over the cells, and the
// first failing cell is reported with its particles numbered as in the tissue.
HealthReport checkTissueHealth(const World& world, const Measurements& m, const HealthLimits& lim, bool shape_due) {
    HealthReport worst;
    for (std::size_t c = 0; c < world.fluid.cells(); ++c) {
        const World cell = cellWorld(world, c);
        Measurements mc = measure(cell);
        mc.water_balance_rel = m.water_balance_rel;
        ShapeMetrics shape;
        if (shape_due) shape = measureShape(cell, world.contact_r0_m);
        HealthReport r = checkHealth(cell, mc, lim, shape_due ? &shape : nullptr);
        for (std::size_t i = 0; i < worst.margin.size(); ++i) worst.margin[i] = std::max(worst.margin[i], r.margin[i]);
        if (!r.ok) {
            for (auto& a : r.fluid) a += static_cast<std::uint32_t>(world.fluid.cellBegin(c));
            for (auto& k : r.wall) k += static_cast<std::uint32_t>(world.wall.ringBegin(c));
            r.message = "cell " + std::to_string(c) + ": " + r.message;
            r.margin = worst.margin;
            return r;
        }
    }
    return worst;
}

}  // namespace

HealthReport checkHealth(const World& world, const Measurements& m, const HealthLimits& lim, const ShapeMetrics* shape) {
    if (isTissue(world)) return checkTissueHealth(world, m, lim, shape != nullptr);
    HealthReport r;
    const auto& f = world.fluid;
    const auto& w = world.wall;
    r.margin[static_cast<int>(Monitor::Finite)] = m.finite ? 0.0 : 1.0;
    r.margin[static_cast<int>(Monitor::Speed)] = m.max_speed_m_s / (lim.max_mach * lim.sound_speed_m_s);
    // Density band: margin 1 at the band's edge, 0 at rho0.
    r.margin[static_cast<int>(Monitor::DensityLow)] =
        f.size() ? std::max(0.0, (1.0 - m.density_ratio_min) / (1.0 - lim.density_ratio_min)) : 0.0;
    r.margin[static_cast<int>(Monitor::DensityHigh)] =
        f.size() ? std::max(0.0, (m.density_ratio_max - 1.0) / (lim.density_ratio_max - 1.0)) : 0.0;
    r.margin[static_cast<int>(Monitor::BondStretch)] =
        w.size() ? std::max(0.0, (m.max_bond_stretch - 1.0) / (lim.max_bond_stretch - 1.0)) : 0.0;
    r.margin[static_cast<int>(Monitor::SelfIntersection)] = m.wall_self_intersects ? 1.0 : 0.0;
    r.margin[static_cast<int>(Monitor::FluidOutside)] = f.size() ? static_cast<double>(m.fluid_outside) : 0.0;
    r.margin[static_cast<int>(Monitor::WaterBalance)] =
        lim.max_water_balance > 0 ? m.water_balance_rel / lim.max_water_balance : 0.0;
    // The soundness criteria of a dried cell (MODEL §4.4), when due. Petals, "no wall lobe encloses fewer than
    // 10 fluid particles": margin limit / fewest particles in a lobe that holds fluid (a lobe of exactly the
    // limit is healthy, 1; no lobe, 0). Voids, "void fraction <= 5 %": margin void fraction / limit.
    if (shape && w.size() >= 3 && f.size() > 0) {
        const bool any = shape->necks > shape->empty_lobes;
        if (lim.min_lobe_particles > 0)
            r.margin[static_cast<int>(Monitor::WallPetals)] =
                any ? static_cast<double>(lim.min_lobe_particles) / std::max(shape->min_lobe_particles, 1) : 0.0;
        if (lim.max_void_fraction > 0)
            r.margin[static_cast<int>(Monitor::FluidVoids)] = shape->void_fraction / lim.max_void_fraction;
    }

    // The first failing monitor, in the order of the enum (non-finite first: it explains the others).
    int failed = -1;
    for (int i = 0; i < kMonitorCount && failed < 0; ++i) {
        const bool bad = (i == static_cast<int>(Monitor::Finite) || i == static_cast<int>(Monitor::SelfIntersection) ||
                          i == static_cast<int>(Monitor::FluidOutside))
                             ? r.margin[static_cast<std::size_t>(i)] > 0
                             : !(r.margin[static_cast<std::size_t>(i)] <= 1.0);  // NaN fails too
        if (bad) failed = i;
    }
    if (failed < 0) return r;
    r.ok = false;
    r.failed = static_cast<Monitor>(failed);
    WallLobes lobes;  // where the smallest lobe is, to name its beads
    if (r.failed == Monitor::WallPetals) lobes = wallLobes(world, world.contact_r0_m);

    // Collect the offending particles.
    const double vlim = lim.max_mach * lim.sound_speed_m_s;
    const Polygon poly{w.x, w.y};
    for (std::uint32_t a = 0; a < f.size(); ++a) {
        const double v = std::hypot(f.vx[a], f.vy[a]);
        const double ratio = f.rho[a] / world.rest_density_kg_m3;
        bool bad = false;
        switch (r.failed) {
        case Monitor::Finite:
            bad = !std::isfinite(f.x[a]) || !std::isfinite(f.y[a]) || !std::isfinite(v) || !std::isfinite(f.rho[a]);
            break;
        case Monitor::Speed: bad = !(v <= vlim); break;
        case Monitor::DensityLow: bad = !(ratio >= lim.density_ratio_min); break;
        case Monitor::DensityHigh: bad = !(ratio <= lim.density_ratio_max); break;
        case Monitor::FluidOutside: bad = w.size() >= 3 && !pointInPolygon(poly, f.x[a], f.y[a]); break;
        default: break;
        }
        if (bad) r.fluid.push_back(a);
    }
    const std::size_t nw = w.size();
    for (std::uint32_t k = 0; k < nw; ++k) {
        const std::size_t k1 = w.next(k);
        bool bad = false;
        switch (r.failed) {
        case Monitor::Finite: bad = !std::isfinite(w.x[k]) || !std::isfinite(w.y[k]) || !std::isfinite(w.vx[k]); break;
        case Monitor::Speed: bad = !(std::hypot(w.vx[k], w.vy[k]) <= vlim); break;
        case Monitor::BondStretch:
            bad = !(std::hypot(w.x[k1] - w.x[k], w.y[k1] - w.y[k]) <= lim.max_bond_stretch * w.rest_length_m[k]);
            break;
        case Monitor::WallPetals: {  // the beads around the smallest lobe
            const std::size_t from = lobes.smallest_first, n = lobes.smallest_count;
            bad = (k + nw - from) % nw < n;
            break;
        }
        case Monitor::SelfIntersection:  // beads whose element crosses a non-adjacent one
            for (std::size_t j = 0; j < nw && !bad; ++j)
                if (j != k && (j + 1) % nw != k && j != k1) bad = edgesCross(poly, k, j);
            break;
        default: break;
        }
        if (bad) r.wall.push_back(k);
    }
    std::ostringstream o;
    o.precision(4);
    o << "health check '" << monitorName(r.failed) << "' failed at step " << m.step << ", t = " << m.time_s << " s: ";
    switch (r.failed) {
    case Monitor::Finite: o << "non-finite position, velocity or density"; break;
    case Monitor::Speed: o << "speed " << m.max_speed_m_s << " m/s exceeds " << vlim << " m/s (" << lim.max_mach << " c0)"; break;
    case Monitor::DensityLow: o << "rho/rho0 = " << m.density_ratio_min << " below " << lim.density_ratio_min; break;
    case Monitor::DensityHigh: o << "rho/rho0 = " << m.density_ratio_max << " above " << lim.density_ratio_max; break;
    case Monitor::BondStretch: o << "wall element stretched to l/l0 = " << m.max_bond_stretch << " (limit " << lim.max_bond_stretch << ")"; break;
    case Monitor::SelfIntersection: o << "the wall polygon crosses itself"; break;
    case Monitor::FluidOutside: o << m.fluid_outside << " fluid particles outside the wall polygon"; break;
    case Monitor::WaterBalance: o << "water balance " << m.water_balance_rel << " exceeds " << lim.max_water_balance; break;
    case Monitor::WallPetals:
        o << "the wall has collapsed round single particles: a lobe of the wall holds only " << lobes.min_lobe_particles
          << " fluid particles (limit " << lim.min_lobe_particles << ", " << lobes.necks << " necks; MODEL §4.4)";
        break;
    case Monitor::FluidVoids:
        o << "the fluid no longer fills the wall: void fraction " << shape->void_fraction << " (limit "
          << lim.max_void_fraction << "), " << shape->fluid_pieces << " fluid pieces, wall area / fluid area "
          << shape->area_balance << " (MODEL §4.4: a collapsed, tangled cell)";
        break;
    case Monitor::Count: break;
    }
    if (!r.fluid.empty()) o << "; fluid: " << listOf(r.fluid, "particle");
    if (!r.wall.empty()) o << "; wall: " << listOf(r.wall, "bead");
    r.message = o.str();
    return r;
}

void HealthRecord::add(const HealthReport& r) {
    for (int i = 0; i < kMonitorCount; ++i) {
        const double v = r.margin[static_cast<std::size_t>(i)];
        if (std::isnan(v) || v > worst[static_cast<std::size_t>(i)]) worst[static_cast<std::size_t>(i)] = std::isnan(v) ? INFINITY : v;
    }
    ++checks;
}

}  // namespace cellsim
