#pragma once
// Comparing SI quantities in tests. doctest::Approx passes when |a - b| < eps (1 + max(|a|, |b|)): the 1 makes
// its tolerance absolute for values far below 1, so on newtons, seconds, metres or kilograms (1e-6 N, 5e-9 s,
// 2e-10 kg) any value passes, including 0 and the wrong sign. rel() replaces the 1 by 1e-300: the tolerance
// is a fraction of the larger magnitude, whatever the unit (and 0 == rel(0) holds: doctest's test is strict).
// Give the fraction the check is sized for, and say in a comment which failure it must catch. For a quantity
// whose expected value is 0, compare |a| with an absolute bound in its own unit instead (rel(0) is met only by
// an exact 0).
#include <doctest/doctest.h>

namespace cellsim::test {

// `expected` within the fraction `tolerance` of max(|actual|, |expected|); default: round-off of a few
// operations in double precision.
inline doctest::Approx rel(double expected, double tolerance = 1e-12) {
    return doctest::Approx(expected).epsilon(tolerance).scale(1e-300);
}

}  // namespace cellsim::test
