#pragma once
// The 2-D membrane ("stadium") reference of a turgid cell between two flat plates (docs/compression.md):
// a ring without bending, pressed to a gap d between the wall's mid-lines, is two flat contact segments of
// length L_c joined by two half circles of diameter d, so
//   A = L_c d + pi d^2 / 4,   L = 2 L_c + pi d,   T = G t_w H (lambda - lambda^-3), lambda = L / L_rest (MODEL §2.1),
//   P = 2 T / (H d)   (Laplace on the half circles),   F = P L_c H   (the load on each plate).
// Two limits, each a 1-D root find per gap: fast (the fluid mass fixed, its area following the equation of
// state K(rho/rho0 - 1) = P, MODEL §2.6) and held (the turgor back at the value the water potential sets).
namespace cellsim {

struct StadiumCell {
    double rest_length_m = 0;        // L_rest: the wall's rest perimeter, sum of l0 [m]
    double shear_modulus_Pa = 0;     // G [Pa]
    double wall_thickness_m = 0;     // t_w [m]
    double height_m = 0;             // H [m]
    double bulk_modulus_Pa = 0;      // K [Pa]
    double rest_density_kg_m3 = 0;   // rho0 [kg m^-3]
    // The wall polygon's area less the fluid's own area (sum of m/rho over H): the wall-fluid contact layer,
    // taken from the uncompressed cell and held fixed [m^2].
    double layer_area_m2 = 0;
    // The bead polygon's length over that of the smooth outline of the same area, less 1, measured on the
    // uncompressed cell (a regular 100-gon: 1.6e-4; the settled wall's small waviness adds to it) [1]. The wall
    // length of a stadium is (1 + excess) times the smooth one's.
    double length_excess = 0;
};

struct StadiumPoint {
    double gap_m = 0;                // d, between the wall's mid-lines [m]
    double turgor_Pa = 0;            // P [Pa]
    double stretch = 1;              // lambda = L / L_rest [1]
    double tension_N = 0;            // T [N]
    double wall_length_m = 0;        // L [m]
    double contact_length_m = 0;     // L_c, one plate's contact [m] (0: the plates do not touch)
    double area_m2 = 0;              // A, the wall's area [m^2]
    double fluid_mass_kg = 0;        // the fluid that fills A less the layer at P [kg]
    double force_N = 0;              // F, the load on each plate [N]
};

// The neo-Hookean wall tension at stretch lambda (MODEL §2.1), zero for lambda <= 1 (a membrane buckles) [N].
double stadiumTension(const StadiumCell& c, double stretch);
// The stretch at which the wall carries tension T [1] (bisection; 1 for T <= 0).
double stadiumStretch(const StadiumCell& c, double tension_N);

// The cell with its turgor P at a gap d: the wall tension P H d / 2 fixes the stretch, the stretch the length,
// the length the contact (L - pi d) / 2 (0 when the wall is shorter than the circle: no contact).
StadiumPoint stadiumAtTurgor(const StadiumCell& c, double gap_m, double turgor_Pa);
// Fast: fluid mass M fixed. The turgor P solves P = 2 T(lambda) / (H d) with the area A = M / (rho0 (1 + P/K) H)
// + layer, L_c = (A - pi d^2/4) / d. A cell that is free at gap d (its round diameter below d) has F = 0.
StadiumPoint stadiumFast(const StadiumCell& c, double gap_m, double fluid_mass_kg);
// Held with a constant osmotic potential: the turgor returns to P = Psi_e - Pi.
StadiumPoint stadiumHeld(const StadiumCell& c, double gap_m, double turgor_Pa);
// Held with van 't Hoff Pi = Pi_ref M_ref / M (MODEL §3.5): P solves P + Pi_ref M_ref / M(P) = Psi_e.
StadiumPoint stadiumHeldVanTHoff(const StadiumCell& c, double gap_m, double osmotic_ref_Pa, double ref_mass_kg,
                                 double external_Pa);
// The relaxation time of the held gap (MODEL §3.2 scaled to the stadium): tau = V / (Lp A_w eps_eff) with
// V / A_w = A / L and eps_eff = (1/K + 1/eps_w)^-1, eps_w = A dP/dA of the stadium at fixed gap [s].
double stadiumRelaxationTime(const StadiumCell& c, double gap_m, double turgor_Pa, double permeability_m_Pa_s);

}  // namespace cellsim
