#include "app/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace cellsim::app {

Progress::Progress(std::string label) : label_(std::move(label)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double fraction, const std::string& detail) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    // On a terminal the line rewrites itself 4 times a second; in a log (CI) a new line every 5 s.
    const bool tty = isatty(fileno(stderr));
    if (elapsed < 1.0 || std::chrono::duration<double>(now - last_).count() < (tty ? 0.25 : 5.0)) return;
    last_ = now;
    shown_ = true;
    const char* lead = tty ? "\r" : "";
    const char* tail = tty ? "   " : "\n";
    if (fraction > 0 && fraction <= 1) {
        const double eta = elapsed * (1 - fraction) / fraction;
        std::fprintf(stderr, "%s%s %5.1f%%  %s  elapsed %.1f s  ETA %.1f s%s", lead, label_.c_str(), 100 * fraction,
                     detail.c_str(), elapsed, eta, tail);
    } else {
        std::fprintf(stderr, "%s%s  %s  elapsed %.1f s%s", lead, label_.c_str(), detail.c_str(), elapsed, tail);
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (shown_ && isatty(fileno(stderr))) std::fprintf(stderr, "\n");
}

}  // namespace cellsim::app
