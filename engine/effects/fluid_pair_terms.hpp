#pragma once
// The fluid pair terms that read the same kernel gradient, composed: continuity density (MODEL §2.7), pressure
// (§2.6) and Morris viscosity (§2.9), each written in its effect's header. The effects register their term in
// World::pair_terms when configured; the stepper's fused pass (engine/step/fluid_pair_pass.cpp) evaluates the
// composition over the pair blocks, the only place a simulation sums them.
#include <cstdint>

#include "engine/core/world.hpp"
#include "engine/effects/continuity_density.hpp"
#include "engine/effects/morris_viscosity.hpp"
#include "engine/effects/pressure.hpp"

namespace cellsim::pair_terms {

// Terms as bits of a compile-time mask.
constexpr int kContinuity = 1, kPressure = 2, kViscosity = 4;

struct Constants {
    double inv_H;    // 1/H [m^-1]: mu_b = m_b / H (MODEL §0.3)
    double two_eta;  // eta_a + eta_b = 2 eta [Pa s] (one fluid)
    double eps2;     // 0.01 h^2 [m^2], Morris's regulariser of r^2
};

inline Constants constantsOf(const World& world, const FluidPairTerms& t) {
    const double h = world.smoothing_length_m;
    return {1.0 / world.height_m, 2.0 * t.viscosity_Pa_s, 0.01 * h * h};
}

// The mask of the registered terms (pressure only once its per-particle coefficient is set).
inline int maskOf(const FluidPairTerms& t) {
    return (t.continuity ? kContinuity : 0) | (t.pressure && t.pressure_coeff ? kPressure : 0) |
           (t.viscosity ? kViscosity : 0);
}

// Per-particle inputs, indexed by particle (stored pairs) or by slot (blocks).
struct Inputs {
    const double *x, *y, *vx, *vy, *m, *rho, *mp;  // [m], v* [m/s], m [kg], rho* [kg m^-3], m (P + p_b)/rho^2
};

struct Outputs {
    double *drho, *fx, *fy;
};

// The terms of one pair (T = double) or of particle a against four partners b (T = f64x4, a's values S =
// double broadcast), given g = (dW/dr)/r / H [m^-5]: the density rates drho_a, drho_b and the force (fx, fy)
// on a, minus it on b. The evaluation is latency-bound (one chain from the square root of r^2 through the
// kernel to the sums), so everything that does not need the kernel is formed first and multiplied by g last.
// Swapping a and b flips dx, dy, dvx, dvy and the pair force is formed from sums and products that commute, so
// it is antisymmetric whichever side is a.
template <int Mask, class S, class T>
inline void pairTerms(const Constants& k, S m_a, T m_b, S mp_a, T mp_b, S rho_a, T rho_b, T dx, T dy, T r2, T g,
                      T dvx, T dvy, T& drho_a, T& drho_b, T& fx, T& fy) {
    constexpr bool C = Mask & kContinuity, P = Mask & kPressure, V = Mask & kViscosity;
    if constexpr (C) continuityRates(m_a, m_b, dx, dy, dvx, dvy, g, drho_a, drho_b);
    if constexpr (P || V) {
        T ax = T{}, ay = T{};
        if constexpr (P) {
            const T s = pressureForceScale(m_a, m_b, mp_a, mp_b);
            ax = s * dx;
            ay = s * dy;
        }
        if constexpr (V) {
            const T s = viscousForceScale(m_a, m_b, k.two_eta, rho_a, rho_b, r2, k.eps2);
            ax += s * dvx;
            ay += s * dvy;
        }
        fx = ax * g;
        fy = ay * g;
    }
}

}  // namespace cellsim::pair_terms
