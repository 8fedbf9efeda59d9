#include "engine/study/compression_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cellsim {

namespace {
constexpr double kPi = std::numbers::pi;

// Bisection of a function that changes sign on [lo, hi] (f(lo) and f(hi) of opposite signs): 200 halvings reach
// the last bit of any double bracket.
template <class F>
double bisect(F f, double lo, double hi) {
    const bool rising = f(hi) > f(lo);
    for (int it = 0; it < 200 && hi - lo > 0; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        ((f(mid) < 0) == rising ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The stadium whose bead polygon is L long at gap d: its contact length (0 for a wall that cannot reach the
// plates) and area, from the smooth outline's length L / (1 + excess).
void shapeFromLength(const StadiumCell& c, StadiumPoint& p, double gap_m, double length_m) {
    const double smooth = length_m / (1 + c.length_excess);
    p.gap_m = gap_m;
    p.wall_length_m = length_m;
    p.contact_length_m = std::max(0.0, 0.5 * (smooth - kPi * gap_m));
    p.area_m2 = p.contact_length_m > 0 ? p.contact_length_m * gap_m + 0.25 * kPi * gap_m * gap_m
                                       : smooth * smooth / (4 * kPi);
}

double fluidArea(const StadiumCell& c, double fluid_mass_kg, double turgor_Pa) {
    return fluid_mass_kg / (c.rest_density_kg_m3 * (1 + turgor_Pa / c.bulk_modulus_Pa) * c.height_m);
}

double fluidMass(const StadiumCell& c, double area_m2, double turgor_Pa) {
    return c.rest_density_kg_m3 * (1 + turgor_Pa / c.bulk_modulus_Pa) * c.height_m * (area_m2 - c.layer_area_m2);
}
}  // namespace

double stadiumTension(const StadiumCell& c, double stretch) {
    if (stretch <= 1) return 0.0;
    return c.shear_modulus_Pa * c.wall_thickness_m * c.height_m * (stretch - 1 / (stretch * stretch * stretch));
}

double stadiumStretch(const StadiumCell& c, double tension_N) {
    if (tension_N <= 0) return 1.0;
    double hi = 2;
    while (stadiumTension(c, hi) < tension_N) hi *= 2;  // T grows without bound: the bracket closes
    return bisect([&](double s) { return stadiumTension(c, s) - tension_N; }, 1.0, hi);
}

StadiumPoint stadiumAtTurgor(const StadiumCell& c, double gap_m, double turgor_Pa) {
    StadiumPoint p;
    p.turgor_Pa = turgor_Pa;
    p.tension_N = 0.5 * turgor_Pa * c.height_m * gap_m;
    p.stretch = stadiumStretch(c, p.tension_N);
    shapeFromLength(c, p, gap_m, p.stretch * c.rest_length_m);
    if (p.contact_length_m <= 0) {
        // Free of the plates: the round cell of that turgor (its diameter below the gap).
        const double diameter = bisect(
            [&](double dd) {
                return stadiumStretch(c, 0.5 * turgor_Pa * c.height_m * dd) * c.rest_length_m / (1 + c.length_excess) -
                       kPi * dd;
            },
            0.0, gap_m);
        p.tension_N = 0.5 * turgor_Pa * c.height_m * diameter;
        p.stretch = stadiumStretch(c, p.tension_N);
        shapeFromLength(c, p, gap_m, p.stretch * c.rest_length_m);
    }
    p.fluid_mass_kg = fluidMass(c, p.area_m2, turgor_Pa);
    p.force_N = turgor_Pa * p.contact_length_m * c.height_m;
    return p;
}

StadiumPoint stadiumFast(const StadiumCell& c, double gap_m, double fluid_mass_kg) {
    // The wall length at turgor P with the plates at d: from the area the fluid fills, or the circle of that
    // area when it fits between the plates.
    auto lengthAt = [&](double turgor_Pa) {
        const double a = fluidArea(c, fluid_mass_kg, turgor_Pa) + c.layer_area_m2;
        const double lc = (a - 0.25 * kPi * gap_m * gap_m) / gap_m;
        return (1 + c.length_excess) * (lc > 0 ? 2 * lc + kPi * gap_m : std::sqrt(4 * kPi * a));
    };
    auto residual = [&](double turgor_Pa) {
        const double length = lengthAt(turgor_Pa), smooth = length / (1 + c.length_excess);
        const double lc = std::max(0.0, 0.5 * (smooth - kPi * gap_m));
        const double diameter = lc > 0 ? gap_m : smooth / kPi;
        return 2 * stadiumTension(c, length / c.rest_length_m) / (c.height_m * diameter) - turgor_Pa;
    };
    // residual(0) >= 0 and it falls with P (more pressure: less area, less stretch, less tension).
    double hi = 1e5;
    while (residual(hi) > 0 && hi < 1e12) hi *= 2;
    const double turgor = residual(0) > 0 ? bisect(residual, 0.0, hi) : 0.0;
    StadiumPoint p;
    p.turgor_Pa = turgor;
    shapeFromLength(c, p, gap_m, lengthAt(turgor));
    p.stretch = p.wall_length_m / c.rest_length_m;
    p.tension_N = stadiumTension(c, p.stretch);
    p.fluid_mass_kg = fluid_mass_kg;
    p.force_N = turgor * p.contact_length_m * c.height_m;
    return p;
}

StadiumPoint stadiumHeld(const StadiumCell& c, double gap_m, double turgor_Pa) {
    return stadiumAtTurgor(c, gap_m, turgor_Pa);
}

StadiumPoint stadiumHeldVanTHoff(const StadiumCell& c, double gap_m, double osmotic_ref_Pa, double ref_mass_kg,
                                 double external_Pa) {
    // P + Pi_ref M_ref / M(P) - Psi_e rises with P (more turgor: more stretch, more area, more water, Pi nearer 0).
    auto residual = [&](double turgor_Pa) {
        const double m = stadiumAtTurgor(c, gap_m, turgor_Pa).fluid_mass_kg;
        return turgor_Pa + osmotic_ref_Pa * ref_mass_kg / m - external_Pa;
    };
    if (residual(0) >= 0) return stadiumAtTurgor(c, gap_m, 0.0);  // flaccid: no turgor to carry a load
    double hi = 1e5;
    while (residual(hi) < 0 && hi < 1e12) hi *= 2;
    return stadiumAtTurgor(c, gap_m, bisect(residual, 0.0, hi));
}

double stadiumRelaxationTime(const StadiumCell& c, double gap_m, double turgor_Pa, double permeability_m_Pa_s) {
    const double dp = 1e-3 * std::max(turgor_Pa, 1e3);
    const StadiumPoint lo = stadiumAtTurgor(c, gap_m, turgor_Pa - dp), hi = stadiumAtTurgor(c, gap_m, turgor_Pa + dp);
    const StadiumPoint mid = stadiumAtTurgor(c, gap_m, turgor_Pa);
    // The water's own area (the layer holds none): dM/M = dP/K + dA/(A - layer) = dP/eps_eff.
    const double fluid_area = mid.area_m2 - c.layer_area_m2;
    const double eps_wall = fluid_area * 2 * dp / (hi.area_m2 - lo.area_m2);
    const double eps_eff = 1 / (1 / c.bulk_modulus_Pa + 1 / eps_wall);
    return fluid_area / (mid.wall_length_m * permeability_m_Pa_s * eps_eff);
}

}  // namespace cellsim
