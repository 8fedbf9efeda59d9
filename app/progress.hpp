#pragma once
#include <chrono>
#include <string>

namespace cellsim::app {

// A one-line progress report with ETA on stderr, shown only for runs that last over a second.
class Progress {
public:
    explicit Progress(std::string label);
    void update(double fraction, const std::string& detail);  // fraction of the run done, 0..1 (or < 0: unknown)
    void finish();

private:
    std::string label_;
    std::chrono::steady_clock::time_point start_, last_;
    bool shown_ = false;
};

}  // namespace cellsim::app
