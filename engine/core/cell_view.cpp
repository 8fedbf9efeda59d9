#include "engine/core/cell_view.hpp"

namespace cellsim {

namespace {

template <typename T>
void copyRange(const std::vector<T>& from, std::vector<T>& to, std::size_t b, std::size_t e) {
    if (from.size() < e) return;  // an array the world does not fill (e.g. no dry solids)
    to.assign(from.begin() + static_cast<std::ptrdiff_t>(b), from.begin() + static_cast<std::ptrdiff_t>(e));
}

}  // namespace

World cellWorld(const World& world, std::size_t c) {
    World w;
    w.height_m = world.height_m;
    w.rest_density_kg_m3 = world.rest_density_kg_m3;
    w.wall_thickness_m = world.wall_thickness_m;
    w.smoothing_length_m = world.smoothing_length_m;
    w.fluid_spacing_m = world.fluid_spacing_m;
    w.dt_s = world.dt_s;
    w.dt_prev_s = world.dt_prev_s;
    w.kernel = world.kernel;
    w.bulk_modulus_Pa = world.bulk_modulus_Pa;
    w.contact_r0_m = world.contact_r0_m;
    w.step = world.step;
    w.time_s = world.time_s;
    w.osmotic_potential_Pa = world.osmotic_potential_Pa;
    w.external_potential_Pa = world.external_potential_Pa;
    w.water_potential_gap_Pa = world.water_potential_gap_Pa;

    const WallState& sw = world.wall;
    const std::size_t b = sw.ringBegin(c), e = sw.ringEnd(c);
    w.wall.bead_mass_kg = sw.bead_mass_kg;
    w.wall.fixed = sw.fixed;
    for (auto [from, to] : {std::pair{&sw.x, &w.wall.x}, {&sw.y, &w.wall.y}, {&sw.vx, &w.wall.vx}, {&sw.vy, &w.wall.vy},
                            {&sw.vx_pred, &w.wall.vx_pred}, {&sw.vy_pred, &w.wall.vy_pred}, {&sw.fx, &w.wall.fx},
                            {&sw.fy, &w.wall.fy}, {&sw.rest_length_m, &w.wall.rest_length_m},
                            {&sw.tension_N, &w.wall.tension_N}})
        copyRange(*from, *to, b, e);

    const FluidState& sf = world.fluid;
    const std::size_t fb = sf.cellBegin(c), fe = sf.cellEnd(c);
    for (auto [from, to] : {std::pair{&sf.x, &w.fluid.x}, {&sf.y, &w.fluid.y}, {&sf.vx, &w.fluid.vx},
                            {&sf.vy, &w.fluid.vy}, {&sf.vx_pred, &w.fluid.vx_pred}, {&sf.vy_pred, &w.fluid.vy_pred},
                            {&sf.rho, &w.fluid.rho}, {&sf.rho_pred, &w.fluid.rho_pred}, {&sf.mass, &w.fluid.mass},
                            {&sf.pressure, &w.fluid.pressure}, {&sf.fx, &w.fluid.fx}, {&sf.fy, &w.fluid.fy},
                            {&sf.solid_mass, &w.fluid.solid_mass}})
        copyRange(*from, *to, fb, fe);
    copyRange(sf.near_wall, w.fluid.near_wall, fb, fe);
    w.initial_fluid_mass_kg = w.fluidMass();
    return w;
}

}  // namespace cellsim
