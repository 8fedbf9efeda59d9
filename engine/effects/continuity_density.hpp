#pragma once
// The continuity equation's pair term (MODEL §2.7 option 1), summed over the fluid pairs by the stepper's fused
// pair pass (engine/step/fluid_pair_pass.cpp), and over the stored pairs for shepard_density.
#include "engine/core/world.hpp"

namespace cellsim::pair_terms {

// d rho_a/dt = sum_b m_b v_ab . grad_a W_ab / H, and its share for b. With g = (dW/dr)/r / H [m^-5],
// v_ab . grad_a W_ab = (v_ab . r_ab) (dW/dr)/r, the same for b (both factors change sign).
// S is a's type (double), T the partners' (double, or four at once).
template <class S, class T>
inline void continuityRates(S m_a, T m_b, T dx, T dy, T dvx, T dvy, T g, T& drho_a, T& drho_b) {
    const T vr = dvx * dx + dvy * dy;
    drho_a = (m_b * vr) * g;
    drho_b = (m_a * vr) * g;
}

}  // namespace cellsim::pair_terms

namespace cellsim {

// Adds d rho/dt = sum_b mu_b v_ab . grad_a W_ab over the stored active pairs (world.fluid_pairs), one pair at a
// time, to f.drho: shepard_density's continuity rate between its passes.
void addContinuityRatesOverStoredPairs(World& world);

}  // namespace cellsim
