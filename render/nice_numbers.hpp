#pragma once
// Round numbers for colour-bar ticks and the scale bar, and their labels.
#include <string>
#include <vector>

namespace cellsim::render {

// Ticks at multiples of 1, 2 or 5 x 10^k inside [lo, hi], at most max_count of them (>= 2).
std::vector<double> niceTicks(double lo, double hi, int max_count);

// The step between the values niceTicks returns (0 if fewer than two).
double tickStep(const std::vector<double>& ticks);

// Largest 1, 2 or 5 x 10^k that does not exceed limit (> 0).
double niceLengthAtMost(double limit);

// value printed with just enough decimals to tell ticks `step` apart; a typographic minus.
std::string formatTick(double value, double step);

}  // namespace cellsim::render
