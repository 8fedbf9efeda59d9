#pragma once
// Health monitors (issue "hard cases"): checked at every measurement (every sample_interval_steps steps).
// A failed check names itself, the offending particles, the step and the time; the run then stops and keeps
// its last good state. The margins (value / limit, < 1 is healthy) of every monitor are tracked over a run.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/param.hpp"
#include "engine/core/shape_metrics.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

enum class Monitor : int { Finite = 0, Speed, DensityLow, DensityHigh, BondStretch, SelfIntersection, FluidOutside,
                           WaterBalance, WallPetals, FluidVoids, Count };
constexpr int kMonitorCount = static_cast<int>(Monitor::Count);
const char* monitorName(Monitor m);

struct HealthLimits {
    double max_mach = 1.0;          // v_max / c0
    double density_ratio_min = 0.7, density_ratio_max = 1.5;  // rho / rho0
    double max_bond_stretch = 1.5;  // l / l0
    double max_water_balance = 1e-9;
    int min_lobe_particles = 0;     // > 0: a wall lobe holding fewer fluid particles fails (MODEL §4.4: 10); off
    double max_void_fraction = 0.05;  // empty area inside the fluid body (MODEL §4.4); 0 = off
    int shape_check_interval = 10;  // the two shape monitors run at every this many-th check (on the sample grid)
    double sound_speed_m_s = 141.4;
    static HealthLimits fromTable(const ParamSet& health, double sound_speed_m_s);
};

struct HealthReport {
    bool ok = true;
    Monitor failed = Monitor::Finite;
    std::string message;                    // "which check, which particles, step, time"
    std::vector<std::uint32_t> fluid, wall; // offending particles
    std::array<double, kMonitorCount> margin{};  // value / limit of each monitor at this check
};

// shape: the MODEL §4.4 metrics of this state when the shape monitors are due (Runner: every
// shape_check_interval-th check), else nullptr (their margins are then 0 for this check).
HealthReport checkHealth(const World& world, const Measurements& m, const HealthLimits& limits,
                         const ShapeMetrics* shape = nullptr);

// Worst margin seen per monitor over a run.
struct HealthRecord {
    std::array<double, kMonitorCount> worst{};
    std::uint64_t checks = 0;
    void add(const HealthReport& r);
    void serialize(StateArchive& ar) {
        for (double& v : worst) ar.io(v);
        ar.io(checks);
    }
};

}  // namespace cellsim
