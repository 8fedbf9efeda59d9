#include "engine/world_state.hpp"

namespace cellsim {

void serialize(StateArchive& ar, World& w) {
    ar.io(w.height_m);
    ar.io(w.rest_density_kg_m3);
    ar.io(w.wall_thickness_m);
    ar.io(w.smoothing_length_m);
    ar.io(w.fluid_spacing_m);
    ar.io(w.dt_s);
    ar.io(w.dt_prev_s);
    int kernel = static_cast<int>(w.kernel);
    ar.io(kernel);
    w.kernel = static_cast<KernelType>(kernel);
    ar.io(w.bulk_modulus_Pa);

    auto& s = w.wall;
    for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.vx_pred, &s.vy_pred, &s.fx, &s.fy, &s.ax_prev, &s.ay_prev,
                    &s.rest_length_m, &s.tension_N})
        ar.io(*v);
    ar.io(s.bead_mass_kg);
    ar.io(s.fixed);
    auto& v = w.virt;
    for (auto* a : {&v.x, &v.y, &v.vx, &v.vy, &v.fx, &v.fy}) ar.io(*a);
    auto& f = w.fluid;
    for (auto* a : {&f.x, &f.y, &f.vx, &f.vy, &f.vx_pred, &f.vy_pred, &f.rho, &f.rho_pred, &f.drho, &f.drho_prev,
                    &f.mass, &f.pressure, &f.fx, &f.fy, &f.ax_prev, &f.ay_prev})
        ar.io(*a);
    ar.io(f.near_wall);

    auto& p = w.fluid_pairs;
    for (auto* a : {&p.list_i, &p.list_j, &p.i, &p.j}) ar.io(*a);
    std::uint64_t count = p.count;
    ar.io(count);
    p.count = count;
    for (auto* a : {&p.dx, &p.dy, &p.r2, &p.w, &p.grad}) ar.io(*a);
    ar.io(w.contact_pairs.fluid);
    ar.io(w.contact_pairs.centre);
    ar.io(w.wall_pairs.k);
    ar.io(w.wall_pairs.l);

    ar.io(w.step);
    ar.io(w.time_s);
    ar.io(w.first_step);
    ar.io(w.initial_fluid_mass_kg);
    ar.io(w.integrated_flux_kg);
    ar.io(w.last_flux_kg_s);
    ar.io(w.water_potential_gap_Pa);
    ar.io(w.osmotic_potential_Pa);
    ar.io(w.external_potential_Pa);
    ar.io(w.permeability_m_Pa_s);
    ar.io(w.has_transport);
    ar.io(w.wall_elastic_energy_J);
}

}  // namespace cellsim
