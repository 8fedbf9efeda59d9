// engine_thread_stress: the engine runs flat out while another thread changes Pi, Lp and Psi_e at random,
// inside and outside their ranges, and this thread reads frames until it has seen 50 frames, 300 changes and
// a clamp. Every frame must be internally consistent. Built without GL so it also runs under ThreadSanitizer
// (CELLSIM_TSAN=ON).
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "app/engine_thread/engine_thread.hpp"
#include "engine/effects/effect.hpp"

using namespace cellsim::app;
using namespace std::chrono_literals;

namespace {

bool allFinite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// Checks one frame on its own; returns "" or what is wrong.
std::string inconsistency(const EngineFrame& f) {
    const cellsim::Snapshot& s = f.snapshot;
    const std::size_t nf = s.fluid_x_m.size(), nw = s.wall_x_m.size();
    for (const auto* v : {&s.fluid_y_m, &s.fluid_vx_m_s, &s.fluid_vy_m_s, &s.fluid_pressure_Pa,
                          &s.fluid_density_kg_m3, &s.fluid_mass_kg})
        if (v->size() != nf) return "fluid array sizes differ";
    if (s.wall_y_m.size() != nw || s.wall_tension_N.size() != nw) return "wall array sizes differ";
    if (f.has_scene && (nf == 0 || nw == 0)) return "empty snapshot";
    for (const auto* v : {&s.fluid_x_m, &s.fluid_y_m, &s.fluid_vx_m_s, &s.fluid_vy_m_s, &s.fluid_pressure_Pa,
                          &s.fluid_density_kg_m3, &s.fluid_mass_kg, &s.wall_x_m, &s.wall_y_m, &s.wall_tension_N})
        if (!allFinite(*v)) return "non-finite particle value";
    for (std::uint32_t i : s.flagged_fluid)
        if (i >= nf) return "flagged fluid index out of range";
    for (std::uint32_t i : s.flagged_wall)
        if (i >= nw) return "flagged wall index out of range";
    const RunHistory& h = f.history;
    if (h.turgor_Pa.size() != h.size() || h.mass_kg.size() != h.size() || h.area_m2.size() != h.size())
        return "history sizes differ";
    if (!allFinite(h.time_s) || !allFinite(h.turgor_Pa) || !allFinite(h.mass_kg) || !allFinite(h.area_m2))
        return "non-finite history";
    for (std::size_t i = 1; i < h.size(); ++i)
        if (h.time_s[i] <= h.time_s[i - 1]) return "history time not increasing";
    const double scalars[] = {s.turgor_Pa, s.time_s, s.area_m2, s.dt_s, s.dt_limit_s, f.measurements.turgor_Pa,
                              f.measurements.mass_kg, f.budget.dt_s, f.budget.limit_s, f.water_balance_rel,
                              f.steps_per_second, f.moisture_ratio, f.area_ratio};
    for (double x : scalars)
        if (!std::isfinite(x)) return "non-finite scalar";
    for (double ms : f.phase_ms_per_step)
        if (!std::isfinite(ms) || ms < 0) return "bad phase cost";
    for (const LiveParameter& p : f.live_parameters) {
        if (!std::isfinite(p.value)) return "non-finite parameter " + p.key;
        const cellsim::EffectInfo* info = cellsim::findEffect(p.table);
        if (!info) return "unknown effect " + p.table;
        for (const auto& spec : info->params)
            if (spec.key == p.key && (p.value < spec.min || p.value > spec.max))
                return "parameter " + p.key + " outside its range";
    }
    if (f.measurements.step > s.step) return "measurement newer than snapshot";
    if (f.stage_index > f.stage_count) return "stage index past the stage count";
    return "";
}

}  // namespace

TEST_CASE("engine_thread_stress: random parameter changes while frames are read") {
    EngineThread engine(std::string(CELLSIM_SCENE_DIR) + "/drying_cell.toml");
    std::atomic<bool> done{false};
    std::atomic<int> changes{0};

    std::thread changer([&] {
        std::mt19937_64 rng(12345);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        // Mostly values the sliders offer (inside each range), one in five beyond the range (clamped with a
        // note) or NaN (refused): Pi in [-1e7, 0] Pa, Lp in [0, 1e-4] m Pa^-1 s^-1, Psi_e in [-1e8, 0] Pa.
        // Pi and Psi_e are never pushed below their ranges: the clamps to -1e7 / -1e8 Pa can blow the cell up
        // within one measurement interval and the engine's neighbour grid then grows without bound (bad_alloc
        // after gigabytes: an engine issue, reported), which tests the machine's memory, not this thread.
        auto pick = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
        while (!done.load()) {
            const bool outside = rng() % 5 == 0;
            switch (rng() % 3) {
            case 0:
                engine.push(cmd::SetParameter{"osmotic_transport", "osmotic_potential_Pa",
                                              outside ? (rng() % 2 ? pick(1e3, 1e6) : std::nan("")) : pick(-1e6, 0)});
                break;
            case 1:
                engine.push(cmd::SetParameter{"osmotic_transport", "permeability_m_Pa_s",
                                              outside ? (rng() % 2 ? -pick(1e-9, 1e-5) : pick(2e-4, 1e-2))
                                                      : std::pow(10.0, pick(-12.0, -5.0))});
                break;
            default:
                engine.push(cmd::SetParameter{"osmotic_transport", "external_potential_Pa",
                                              outside ? (rng() % 2 ? pick(1e3, 1e6) : std::nan("")) : pick(-1e6, 0)});
                break;
            }
            ++changes;
            std::this_thread::sleep_for(std::chrono::microseconds(200 + rng() % 3000));
        }
    });

    const auto start = std::chrono::steady_clock::now();
    std::uint64_t frames = 0, last_serial = 0, last_step = 0, run_id = 0, resets = 0, reset_run = 0;
    bool saw_clamp = false;
    std::string problem;
    // Until enough has happened (counts, not a duration: a slow machine or TSan takes longer, never fails for
    // it), bounded at 10 minutes only so that a stalled engine ends as a failure rather than a hang.
    auto enough = [&] { return frames >= 50 && changes.load() >= 300 && saw_clamp && last_step > 0; };
    while (!enough() && std::chrono::steady_clock::now() - start < 600s && problem.empty()) {
        if (!engine.refresh()) {
            std::this_thread::sleep_for(1ms);
            continue;
        }
        const EngineFrame& f = engine.frame();
        ++frames;
        problem = inconsistency(f);
        if (f.serial <= last_serial) problem = "serial did not increase";
        if (f.run_id != run_id) {  // a new run (reset below) starts its steps again
            run_id = f.run_id;
            last_step = 0;
        }
        if (f.snapshot.step < last_step) problem = "step number decreased within a run";
        last_serial = f.serial;
        last_step = f.snapshot.step;
        for (const auto& n : f.notes) saw_clamp = saw_clamp || n.find("clamped") != std::string::npos;
        if (!f.healthy && f.run_id != reset_run && resets < 20) {  // extremes may wreck the cell: start again
            MESSAGE("health check failed (" << f.failed_check << "), resetting");
            engine.push(cmd::Reset{});
            reset_run = f.run_id;
            ++resets;
        }
        if (!f.error.empty() && f.run_id != reset_run) {  // reported, not crashed: start again and go on
            MESSAGE("engine error reported in the frame (" << f.error << "), resetting");
            engine.push(cmd::Reset{});
            reset_run = f.run_id;
            ++resets;
        }
    }
    done = true;
    changer.join();
    engine.refresh();
    const std::uint64_t steps = engine.frame().snapshot.step;
    MESSAGE(frames << " frames, " << changes.load() << " parameter changes, " << resets << " resets, last step "
                   << steps);
    CHECK_MESSAGE(problem.empty(), problem);
    CHECK(enough());  // reached, not stopped by the bound
    CHECK(steps > 0);
}
