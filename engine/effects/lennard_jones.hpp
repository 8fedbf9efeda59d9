#pragma once
// Lennard-Jones-type contact law shared by the wall-fluid and wall-wall effects (MODEL §2.4, §2.5):
//   F(r) = f0 [ (r0/r)^p1 - (r0/r)^p2 ]   (> 0 repulsive), zero at r = r0.
#include <cmath>

namespace cellsim::effects {

inline double integerPower(double s, int p) {
    double r = 1.0;
    for (int i = 0; i < p; ++i) r *= s;
    return r;
}

// phi(s) = s^-p1 - s^-p2 with s = r/r0, written with t = r0/r to avoid divisions.
inline double ljShape(double t, int p1, int p2) { return integerPower(t, p1) - integerPower(t, p2); }

// |d phi / d s| at s, for the pair stiffness f0 |phi'(s)| / r0 used by the stability limits.
inline double ljShapeSlope(double s, int p1, int p2) {
    return std::abs(-p1 * std::pow(s, -p1 - 1) + p2 * std::pow(s, -p2 - 1));
}

}  // namespace cellsim::effects
