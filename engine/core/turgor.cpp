#include "engine/core/turgor.hpp"

#include "engine/core/worker_pool.hpp"

namespace cellsim {

namespace {

struct VolumeSums {
    double pv = 0, v = 0, pv_all = 0, v_all = 0;  // [Pa m^3], [m^3]: away from the wall, and of all particles
    double mass = 0, solid = 0;                   // [kg]: fluid mass and its dry solids (WithMass only)
    VolumeSums operator+(const VolumeSums& o) const {
        return {pv + o.pv, v + o.v, pv_all + o.pv_all, v_all + o.v_all, mass + o.mass, solid + o.solid};
    }
};

// The sums over the fluid, each field added as WorkerPool::sumHalves adds one term, so the masses have the
// bits of World::fluidMass() and the solids' sum.
template <bool WithMass>
VolumeSums volumeSums(const World& world) {
    const auto& f = world.fluid;
    const bool have_flags = f.near_wall.size() == f.size();
    const bool have_solids = !f.solid_mass.empty();
    return WorkerPool::sumHalves<VolumeSums>(world.pool, f.size(), [&](std::size_t a) {
        const double vol = f.mass[a] / f.rho_pred[a];
        const double interior = have_flags && !f.near_wall[a] ? 1.0 : 0.0;
        VolumeSums s{interior * vol * f.pressure[a], interior * vol, vol * f.pressure[a], vol};
        if constexpr (WithMass) {
            s.mass = f.mass[a];
            s.solid = have_solids ? f.solid_mass[a] : 0.0;
        }
        return s;
    });
}

VolumeSums volumeTerms(const FluidState& f, std::size_t a) {
    const double vol = f.mass[a] / f.rho_pred[a];
    const double interior = f.near_wall.size() == f.size() && !f.near_wall[a] ? 1.0 : 0.0;
    return {interior * vol * f.pressure[a], interior * vol, vol * f.pressure[a], vol, f.mass[a],
            f.solid_mass.empty() ? 0.0 : f.solid_mass[a]};
}

double turgorOf(const VolumeSums& s) {
    if (s.v > 0) return s.pv / s.v;
    return s.v_all > 0 ? s.pv_all / s.v_all : 0.0;
}

}  // namespace

double interiorTurgor(const World& world) { return turgorOf(volumeSums<false>(world)); }

TurgorAndWater interiorTurgorAndWaterMass(const World& world) {
    const VolumeSums s = volumeSums<true>(world);
    return {turgorOf(s), s.mass - s.solid};
}

TurgorAndWater cellTurgorAndWaterMass(const World& world, std::size_t c) {
    VolumeSums s;
    for (std::size_t a = world.fluid.cellBegin(c); a < world.fluid.cellEnd(c); ++a) s = s + volumeTerms(world.fluid, a);
    return {turgorOf(s), s.mass - s.solid};
}

}  // namespace cellsim
