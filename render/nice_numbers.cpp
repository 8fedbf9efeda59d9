#include "render/nice_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cellsim::render {

std::vector<double> niceTicks(double lo, double hi, int max_count) {
    std::vector<double> ticks;
    if (!(hi > lo) || max_count < 2) return ticks;
    const double span = hi - lo;
    // Smallest 1-2-5 step that gives at most max_count ticks.
    const double magnitude = std::pow(10.0, std::floor(std::log10(span / max_count)));
    for (double mantissa : {1.0, 2.0, 5.0, 10.0, 20.0}) {
        const double step = mantissa * magnitude;
        const double first = std::ceil(lo / step - 1e-9) * step;
        const int count = static_cast<int>(std::floor((hi - first) / step + 1e-9)) + 1;
        if (count <= max_count) {
            for (int i = 0; i < count; ++i) {
                double tick = first + i * step;
                if (std::abs(tick) < 1e-9 * step) tick = 0.0;  // no "-0"
                ticks.push_back(tick);
            }
            return ticks;
        }
    }
    return ticks;
}

double tickStep(const std::vector<double>& ticks) {
    return ticks.size() >= 2 ? ticks[1] - ticks[0] : 0.0;
}

double niceLengthAtMost(double limit) {
    if (!(limit > 0.0)) return 0.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(limit)));
    for (double mantissa : {5.0, 2.0, 1.0}) {
        if (mantissa * magnitude <= limit * (1.0 + 1e-12)) return mantissa * magnitude;
    }
    return magnitude;
}

std::string formatTick(double value, double step) {
    int decimals = 0;
    if (step > 0.0) decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value));
    const bool negative = value < 0.0 && std::string(buffer).find_first_not_of("0.") != std::string::npos;
    return negative ? "\u2212" + std::string(buffer) : std::string(buffer);
}

}  // namespace cellsim::render
