#pragma once
// Steady-state test (MODEL §6.3), over a sliding window of simulated time:
//   |dM|/M < mass_tolerance, |dA|/A < area_tolerance, |Psi_c - Psi_e| < potential_tolerance (exchange on),
//   kinetic energy < kinetic_ratio * wall elastic energy, or < kinetic_floor (flaccid states).
#include <deque>

#include "engine/core/diagnostics.hpp"
#include "engine/core/param.hpp"
#include "engine/core/state_archive.hpp"

namespace cellsim {

class SteadyStateDetector {
public:
    SteadyStateDetector() = default;
    explicit SteadyStateDetector(const ParamSet& steady_table, bool exchange_on);

    // Feed one measurement; returns true when the window ending here satisfies every criterion.
    bool add(const Measurements& m);
    void reset() { window_.clear(); }
    bool steady() const { return steady_; }
    void serialize(StateArchive& ar);

private:
    struct Sample {
        double t, mass, area;
    };
    double window_s_ = 10e-6, mass_tol_ = 1e-5, area_tol_ = 1e-4, psi_tol_ = 1e3, ke_ratio_ = 1e-6, ke_floor_ = 1e-15;
    bool exchange_ = false;
    bool steady_ = false;
    std::deque<Sample> window_;
};

}  // namespace cellsim
