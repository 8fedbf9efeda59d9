#include "engine/core/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/cell_view.hpp"
#include "engine/core/geometry.hpp"
#include "engine/core/turgor.hpp"

namespace cellsim {

namespace {

// The rigid plates' readings, for the one cell or the whole tissue between them.
void readPlates(const World& world, Measurements& m) {
    if (!world.plates.engaged) return;
    m.plate_gap_m = world.plates.gap_m;
    m.plate_strain = world.plates.strain();
    m.plate_force_N = world.plates.force_N();
    m.contact_length_m = world.plates.contactLength_m();
}

Measurements measureTissue(const World& world) {
    const std::vector<Measurements> cells = measureCells(world);
    Measurements m;
    m.step = world.step;
    m.time_s = world.time_s;
    const double n = static_cast<double>(cells.size());
    m.density_ratio_min = 1e300;
    m.density_ratio_max = -1e300;
    for (const Measurements& c : cells) {
        for (auto [total, value] : {std::pair{&m.turgor_Pa, c.turgor_Pa}, {&m.turgor_all_Pa, c.turgor_all_Pa},
                                    {&m.young_laplace_Pa, c.young_laplace_Pa}, {&m.mean_tension_N, c.mean_tension_N},
                                    {&m.hoop_strain, c.hoop_strain}, {&m.area_m2, c.area_m2},
                                    {&m.perimeter_m, c.perimeter_m}, {&m.hull_perimeter_m, c.hull_perimeter_m},
                                    {&m.d_eq_m, c.d_eq_m}, {&m.d_feret_m, c.d_feret_m}, {&m.major_m, c.major_m},
                                    {&m.minor_m, c.minor_m}, {&m.circularity, c.circularity},
                                    {&m.roundness, c.roundness}, {&m.elongation, c.elongation},
                                    {&m.compactness, c.compactness}})
            *total += value / n;
        m.mass_kg += c.mass_kg;
        m.kinetic_J += c.kinetic_J;
        m.max_speed_m_s = std::max(m.max_speed_m_s, c.max_speed_m_s);
        m.max_bond_stretch = std::max(m.max_bond_stretch, c.max_bond_stretch);
        m.density_ratio_min = std::min(m.density_ratio_min, c.density_ratio_min);
        m.density_ratio_max = std::max(m.density_ratio_max, c.density_ratio_max);
        m.fluid_outside += c.fluid_outside;
        m.wall_self_intersects = m.wall_self_intersects || c.wall_self_intersects;
        m.finite = m.finite && c.finite;
    }
    m.wall_elastic_J = world.wall_elastic_energy_J;
    m.osmotic_Pa = world.osmotic_potential_Pa;
    m.external_Pa = world.external_potential_Pa;
    m.potential_gap_Pa = world.water_potential_gap_Pa;
    readPlates(world, m);
    if (!cells.empty()) m.water_balance_rel = cells.front().water_balance_rel;
    return m;
}

}  // namespace

std::vector<Measurements> measureCells(const World& world) {
    if (!isTissue(world)) return {measure(world)};
    const double mass = world.fluidMass();
    const double balance = mass > 0 ? std::abs((mass - world.initial_fluid_mass_kg) - world.integrated_flux_kg) / mass : 0.0;
    std::vector<Measurements> out;
    for (std::size_t c = 0; c < world.fluid.cells(); ++c) {
        out.push_back(measure(cellWorld(world, c)));
        out.back().water_balance_rel = balance;
    }
    return out;
}

Measurements measure(const World& world) {
    if (isTissue(world)) return measureTissue(world);
    Measurements m;
    m.step = world.step;
    m.time_s = world.time_s;
    const auto& f = world.fluid;
    const auto& w = world.wall;

    m.turgor_Pa = interiorTurgor(world);
    double pv = 0, v = 0, ke = 0, mass = 0, vmax2 = 0;
    m.density_ratio_min = f.size() ? 1e300 : 1.0;
    m.density_ratio_max = f.size() ? -1e300 : 1.0;
    for (std::size_t a = 0; a < f.size(); ++a) {
        const double vol = f.mass[a] / f.rho_pred[a];
        pv += vol * f.pressure[a];
        v += vol;
        const double v2 = f.vx[a] * f.vx[a] + f.vy[a] * f.vy[a];
        ke += 0.5 * f.mass[a] * v2;
        vmax2 = std::max(vmax2, v2);
        mass += f.mass[a];
        const double ratio = f.rho[a] / world.rest_density_kg_m3;
        m.density_ratio_min = std::min(m.density_ratio_min, ratio);
        m.density_ratio_max = std::max(m.density_ratio_max, ratio);
        if (!std::isfinite(f.x[a]) || !std::isfinite(f.y[a]) || !std::isfinite(f.vx[a]) || !std::isfinite(f.vy[a]) ||
            !std::isfinite(f.rho[a]))
            m.finite = false;
    }
    m.turgor_all_Pa = v > 0 ? pv / v : 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
        const double v2 = w.vx[k] * w.vx[k] + w.vy[k] * w.vy[k];
        ke += 0.5 * w.bead_mass_kg * v2;
        vmax2 = std::max(vmax2, v2);
        if (!std::isfinite(w.x[k]) || !std::isfinite(w.y[k]) || !std::isfinite(w.vx[k]) || !std::isfinite(w.vy[k]))
            m.finite = false;
    }
    // X counts water only (MODEL §6.2); the water balance uses the whole fluid mass, which the declaration of
    // dry solids does not change.
    m.mass_kg = mass;
    for (double sm : f.solid_mass) m.mass_kg -= sm;
    m.kinetic_J = ke;
    m.max_speed_m_s = std::sqrt(vmax2);
    m.wall_elastic_J = world.wall_elastic_energy_J;
    m.osmotic_Pa = world.osmotic_potential_Pa;
    m.external_Pa = world.external_potential_Pa;
    m.potential_gap_Pa = world.water_potential_gap_Pa;
    readPlates(world, m);
    if (mass > 0)
        m.water_balance_rel = std::abs((mass - world.initial_fluid_mass_kg) - world.integrated_flux_kg) / mass;

    if (w.size() >= 3 && m.finite) {
        const Polygon poly{w.x, w.y};
        m.area_m2 = std::abs(signedArea(poly));
        m.perimeter_m = perimeter(poly);
        m.hull_perimeter_m = hullPerimeter(poly);
        m.d_feret_m = feretDiameter(poly);
        m.d_eq_m = std::sqrt(4 * m.area_m2 / std::numbers::pi);
        const EllipseAxes e = ellipseAxes(poly);
        m.major_m = e.major_m;
        m.minor_m = e.minor_m;
        m.circularity = 4 * std::numbers::pi * m.area_m2 / (m.perimeter_m * m.perimeter_m);
        if (e.major_m > 0) {
            m.roundness = 4 * m.area_m2 / (std::numbers::pi * e.major_m * e.major_m);
            m.compactness = m.d_eq_m / e.major_m;
        }
        if (e.minor_m > 0) m.elongation = e.major_m / e.minor_m;

        double rest = 0, tension = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const std::size_t k1 = w.next(k);
            rest += w.rest_length_m[k];
            const double l = std::hypot(w.x[k1] - w.x[k], w.y[k1] - w.y[k]);
            m.max_bond_stretch = std::max(m.max_bond_stretch, l / w.rest_length_m[k]);
            if (k < w.tension_N.size()) tension += w.tension_N[k];
        }
        m.hoop_strain = m.perimeter_m / rest - 1;
        m.mean_tension_N = tension / static_cast<double>(w.size());
        const double radius = std::sqrt(m.area_m2 / std::numbers::pi);
        m.young_laplace_Pa = m.mean_tension_N / (radius * world.height_m);

        for (std::size_t a = 0; a < f.size(); ++a)
            if (!pointInPolygon(poly, f.x[a], f.y[a])) ++m.fluid_outside;
        m.wall_self_intersects = selfIntersects(poly);
    }
    return m;
}

}  // namespace cellsim
