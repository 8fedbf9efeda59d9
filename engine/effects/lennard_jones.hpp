#pragma once
// Lennard-Jones-type contact law shared by the wall-fluid and wall-wall effects (MODEL §2.4, §2.5):
//   F(r) = f0 [ (r0/r)^p1 - (r0/r)^p2 ]   (> 0 repulsive), zero at r = r0.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/world.hpp"

namespace cellsim::effects {

// s^p by repeated squaring: s^12 in 5 multiplications with a dependency chain of 4, not 12 (the contact
// loop's cost was this chain).
inline double integerPower(double s, int p) {
    double r = 1.0;
    for (double b = s; p > 0; p >>= 1, b *= b)
        if (p & 1) r *= b;
    return r;
}

// phi(s) = s^-p1 - s^-p2 with s = r/r0, written with t = r0/r to avoid divisions.
inline double ljShape(double t, int p1, int p2) { return integerPower(t, p1) - integerPower(t, p2); }

// |d phi / d s| at s, for the pair stiffness f0 |phi'(s)| / r0 used by the stability limits.
inline double ljShapeSlope(double s, int p1, int p2) {
    return std::abs(-p1 * std::pow(s, -p1 - 1) + p2 * std::pow(s, -p2 - 1));
}

// The contact law with its stiffness bounded: for r < s_lin r0 the force continues linearly with the slope it
// has at s_lin r0 instead of growing like r^-p1. Deeper penetration is a numerical state, not physics, and the
// stability limits are evaluated at s = 0.8 (DESIGN lesson 6: bound stiffness by the step), so s_lin = 0.8 keeps
// them valid for any overlap: a particle seeded on top of a bead is pushed out at a bounded speed instead of
// being shot away. Returns phi(s) - shift, the force over f0.
class BoundedLennardJones {
public:
    BoundedLennardJones(double r0_m, int p1, int p2, double shift, double s_lin)
        : r0_m_(r0_m), inv_r0_(1.0 / r0_m), p1_(p1), p2_(p2), shift_(shift), s_lin_(s_lin) {
        if (s_lin_ > 0) {
            phi_lin_ = ljShape(1.0 / s_lin_, p1_, p2_) - shift_;
            slope_lin_ = ljShapeSlope(s_lin_, p1_, p2_);
        }
    }
    double forceOverF0(double r_m) const { return forceOverF0(r_m, 1.0 / r_m); }
    // The same with 1/r given (the caller needs it for the unit vector: one division per pair).
    double forceOverF0(double r_m, double inv_r) const {
        const double s = r_m * inv_r0_;
        if (s < s_lin_) return phi_lin_ + slope_lin_ * (s_lin_ - s);
        return ljShape(r0_m_ * inv_r, p1_, p2_) - shift_;
    }
    // The same for exponents known when compiling (the caller checks p1(), p2()): the same operations, unrolled.
    template <int P1, int P2>
    double forceOverF0(double r_m, double inv_r) const {
        const double s = r_m * inv_r0_;
        if (s < s_lin_) return phi_lin_ + slope_lin_ * (s_lin_ - s);
        return ljShape(r0_m_ * inv_r, P1, P2) - shift_;
    }
    int p1() const { return p1_; }
    int p2() const { return p2_; }

private:
    double r0_m_, inv_r0_;
    int p1_, p2_;
    double shift_, s_lin_, phi_lin_ = 0, slope_lin_ = 0;
};

// Time-step limit [s] of a rigid body (the plates, the probe) pressing particles with this law: 2/omega
// (leapfrog, MODEL §5.3) of the lightest particle it can touch on the pair stiffness f0 |phi'(0.8)| / r0 at the
// bounded law's stiffest point, and a travel of at most r0/10 per step at speed_m_s.
inline double rigidContactStepLimit_s(const World& world, double f0_N, double r0_m, int p1, int p2,
                                      double speed_m_s) {
    const double k = f0_N * ljShapeSlope(0.8, p1, p2) / r0_m;
    double m = world.wall.size() && !world.wall.fixed ? world.wall.bead_mass_kg : 1e300;
    for (double mf : world.fluid.mass) m = std::min(m, mf);
    double dt = m < 1e300 ? 2.0 / std::sqrt(k / m) : std::numeric_limits<double>::infinity();
    if (speed_m_s > 0) dt = std::min(dt, 0.1 * r0_m / speed_m_s);
    return dt;
}

}  // namespace cellsim::effects
