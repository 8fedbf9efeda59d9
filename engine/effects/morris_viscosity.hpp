#pragma once
// Morris, Fox & Zhu laminar viscosity's pair term (MODEL §2.9 option M), summed over the fluid pairs by the
// stepper's fused pair pass (engine/step/fluid_pair_pass.cpp).

namespace cellsim::pair_terms {

// dv_a/dt = sum_b mu_b (eta_a + eta_b) (r_ab . grad_a W_ab) / (rho_a rho_b (r_ab^2 + 0.01 h^2)) v_ab: with
// r_ab . grad_a W_ab = r^2 (dW/dr)/r (< 0), the force on a is s v_ab g with this s, g = (dW/dr)/r / H [m^-5];
// two_eta = eta_a + eta_b [Pa s] (one fluid), eps2 = 0.01 h^2 [m^2], Morris's regulariser of r^2.
template <class S, class T>
inline T viscousForceScale(S m_a, T m_b, double two_eta, S rho_a, T rho_b, T r2, double eps2) {
    return m_a * m_b * two_eta * r2 / (rho_a * rho_b * (r2 + eps2));
}

}  // namespace cellsim::pair_terms
