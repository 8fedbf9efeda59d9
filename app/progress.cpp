#include "app/progress.hpp"

#include <cstdio>

namespace cellsim::app {

Progress::Progress(std::string label) : label_(std::move(label)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double fraction, const std::string& detail) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 1.0 || std::chrono::duration<double>(now - last_).count() < 0.25) return;
    last_ = now;
    shown_ = true;
    if (fraction > 0 && fraction <= 1) {
        const double eta = elapsed * (1 - fraction) / fraction;
        std::fprintf(stderr, "\r%s %5.1f%%  %s  elapsed %.1f s  ETA %.1f s   ", label_.c_str(), 100 * fraction,
                     detail.c_str(), elapsed, eta);
    } else {
        std::fprintf(stderr, "\r%s  %s  elapsed %.1f s   ", label_.c_str(), detail.c_str(), elapsed);
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (shown_) std::fprintf(stderr, "\n");
}

}  // namespace cellsim::app
