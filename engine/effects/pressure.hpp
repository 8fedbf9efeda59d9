#pragma once
// The symmetric SPH pressure force's pair term (MODEL §2.6), summed over the fluid pairs by the stepper's fused
// pair pass (engine/step/fluid_pair_pass.cpp).

namespace cellsim::pair_terms {

// F_a = -sum_b m_a mu_b ((P_a + p_b)/rho_a^2 + (P_b + p_b)/rho_b^2) grad_a W_ab with mu_b = m_b / H and
// mp = m (P + p_b)/rho^2 per particle: the force on a is s r_ab g with this s, and g = (dW/dr)/r / H [m^-5].
template <class S, class T>
inline T pressureForceScale(S m_a, T m_b, S mp_a, T mp_b) {
    return -(m_b * mp_a + m_a * mp_b);
}

}  // namespace cellsim::pair_terms
