#include "engine/core/world_state.hpp"

#include <cmath>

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
    ar.io(w.contact_r0_m);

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
    ar.io(f.solid_mass);

    auto& p = w.fluid_pairs;
    for (auto* a : {&p.list_i, &p.list_j, &p.i, &p.j}) ar.io(*a);
    std::uint64_t count = p.count;
    ar.io(count);
    p.count = count;
    for (auto* a : {&p.dx, &p.dy, &p.r2, &p.w, &p.grad}) ar.io(*a);
    ar.io(w.contact_pairs.fluid);
    ar.io(w.contact_pairs.centre);
    ar.io(w.contact_pairs.force_count);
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
    ar.io(w.wall_modulus_factor);
}

void validateLoadedWorld(const StateArchive& ar, const World& w) {
    const std::size_t nw = w.wall.x.size(), nf = w.fluid.x.size();
    const auto& s = w.wall;
    for (const auto* v : {&s.y, &s.vx, &s.vy, &s.vx_pred, &s.vy_pred, &s.fx, &s.fy, &s.ax_prev, &s.ay_prev,
                          &s.rest_length_m, &s.tension_N})
        if (v->size() != nw) ar.fail("wall arrays of different lengths");
    const auto& v = w.virt;
    for (const auto* a : {&v.x, &v.y, &v.vx, &v.vy, &v.fx, &v.fy})
        if (a->size() != nw) ar.fail("virtual bead arrays of different lengths");
    const auto& f = w.fluid;
    for (const auto* a : {&f.y, &f.vx, &f.vy, &f.vx_pred, &f.vy_pred, &f.rho, &f.rho_pred, &f.drho, &f.drho_prev,
                          &f.mass, &f.pressure, &f.fx, &f.fy, &f.ax_prev, &f.ay_prev})
        if (a->size() != nf) ar.fail("fluid arrays of different lengths");
    if (f.near_wall.size() != nf) ar.fail("fluid arrays of different lengths");
    if (!f.solid_mass.empty() && f.solid_mass.size() != nf) ar.fail("fluid arrays of different lengths");
    for (std::size_t a = 0; a < f.solid_mass.size(); ++a)
        if (!(f.solid_mass[a] >= 0) || !(f.solid_mass[a] <= f.mass[a])) ar.fail("a dry-matter share out of range");
    if (!(w.wall_modulus_factor > 0) || !std::isfinite(w.wall_modulus_factor)) ar.fail("wall modulus factor not positive");
    const auto& p = w.fluid_pairs;
    const std::size_t np = p.list_i.size();
    if (p.list_j.size() != np || p.i.size() != p.j.size() || p.count > p.i.size() || p.dx.size() != p.i.size() ||
        p.dy.size() != p.i.size() || p.r2.size() != p.i.size() || p.grad.size() != p.i.size() ||
        (!p.w.empty() && p.w.size() != p.i.size()) || (!p.i.empty() && p.i.size() < np))
        ar.fail("fluid pair arrays of different lengths");
    for (std::size_t q = 0; q < np; ++q)
        if (p.list_i[q] >= nf || p.list_j[q] >= nf) ar.fail("fluid pair index out of range");
    for (std::size_t q = 0; q < p.count; ++q)
        if (p.i[q] >= nf || p.j[q] >= nf) ar.fail("fluid pair index out of range");
    const auto& c = w.contact_pairs;
    if (c.fluid.size() != c.centre.size()) ar.fail("contact pair arrays of different lengths");
    for (std::size_t q = 0; q < c.fluid.size(); ++q)
        if (c.fluid[q] >= nf || c.centre[q] >= 2 * nw) ar.fail("contact pair index out of range");
    const auto& wp = w.wall_pairs;
    if (wp.k.size() != wp.l.size()) ar.fail("wall pair arrays of different lengths");
    for (std::size_t q = 0; q < wp.k.size(); ++q)
        if (wp.k[q] >= nw || wp.l[q] >= nw) ar.fail("wall pair index out of range");
    for (double m : f.mass)
        if (!(m > 0)) ar.fail("a fluid mass is not positive");
    for (double l : s.rest_length_m)
        if (!(l > 0)) ar.fail("a wall rest length is not positive");
    if (!(w.dt_s > 0) || !(w.dt_prev_s > 0) || !(w.smoothing_length_m >= 0) || !(s.bead_mass_kg > 0) ||
        !(w.height_m > 0) || !(w.rest_density_kg_m3 > 0))
        ar.fail("a time step, smoothing length, mass or size is not positive");
    if (static_cast<int>(w.kernel) < 0 || static_cast<int>(w.kernel) > 2) ar.fail("unknown kernel");
}

}  // namespace cellsim
