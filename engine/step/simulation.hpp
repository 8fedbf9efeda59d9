#pragma once
// The stepper: owns the world and the scene's effects, runs the phases of a step in order, times and counts
// every effect and phase, and guards the time step against the stability limits (MODEL §5.3).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/effects/effect.hpp"
#include "engine/step/fluid_pair_pass.hpp"
#include "engine/step/neighbour_search.hpp"
#include "engine/scene/scene.hpp"
#include "engine/snapshot.hpp"
#include "engine/core/world.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim {

struct SimulationOptions {
    bool allow_unstable_dt = false;  // force past the guard (only to test that the health monitors catch it)
};

struct EffectStat {
    std::string name;
    std::uint64_t calls = 0;   // phase invocations
    double seconds = 0;        // wall time spent inside the effect [s]
};

struct StepBudget {
    double dt_s = 0;
    double limit_s = 0;                 // the smallest of all limits [s]
    std::string binding;                // which limit binds
    std::vector<StepLimit> limits;      // every finite limit, one per effect that imposes one
    double margin() const { return limit_s > 0 ? dt_s / limit_s : 0; }  // < 1 is stable
};

class Simulation {
public:
    explicit Simulation(Scene scene, SimulationOptions options = {});

    void step();
    void run(std::uint64_t steps) {
        for (std::uint64_t i = 0; i < steps; ++i) step();
    }

    const World& world() const { return world_; }
    World& world() { return world_; }
    const Scene& scene() const { return scene_; }
    Measurements measure() const { return cellsim::measure(world_); }
    Snapshot snapshot() const;
    StepBudget stepBudget() const;

    // Change a parameter of a listed effect while running (app sliders, protocol stages). A value the step
    // cannot integrate is clamped to the largest stable one; the returned note says so ("" when accepted as
    // given). Throws InputError for an unknown table/key or a value outside the parameter's range.
    std::string setParameter(const std::string& table, const std::string& key, double value);
    double parameter(const std::string& table, const std::string& key) const;
    bool hasEffect(const std::string& name) const;

    const std::vector<EffectStat>& effectStats() const { return effect_stats_; }
    const std::array<double, kPhaseCount>& phaseSeconds() const { return phase_seconds_; }
    const NeighbourSearch& neighbours() const { return neighbours_; }
    // The fused fluid pair pass (counted in the forces phase too): its wall time [s] and last active pair count.
    double pairPassSeconds() const { return pair_pass_seconds_; }
    std::size_t activeFluidPairs() const { return pair_pass_.activePairs(); }
    std::uint64_t neighbourRebuilds() const { return neighbours_.rebuilds(); }
    int threads() const { return pool_ ? pool_->threads() : 1; }
    const WorkerPool* pool() const { return pool_.get(); }

    // Everything that evolves: world, effect parameters and internal state, neighbour lists, counters.
    // Loading requires the same scene (names and counts are checked).
    void serialize(StateArchive& ar);
    std::uint64_t stateHash() const;  // FNV-1a of the serialized world (determinism checks)

private:
    Effect* effect(const std::string& name) const;
    double followedStep() const;  // min(dt_max, safety * limit) when numerics.dt_mode = "follow_limit"
    void configureAll();
    void configureEffects();  // every effect's configure, with fresh neighbour requests and pair terms

    Scene scene_;
    World world_;
    SimulationOptions options_;
    std::vector<std::unique_ptr<Effect>> effects_;     // the scene's effects only, in registry order
    std::vector<std::string> effect_names_;
    std::array<std::vector<std::size_t>, kPhaseCount> phase_lists_;  // indices into effects_
    std::vector<EffectStat> effect_stats_;
    std::array<double, kPhaseCount> phase_seconds_{};
    NeighbourSearch neighbours_;
    FluidPairPass pair_pass_;
    double pair_pass_seconds_ = 0;
    std::unique_ptr<WorkerPool> pool_;  // null with one thread
    bool follow_limit_ = false;
    double dt_max_s_ = 0, dt_safety_ = 0.75;
    std::uint64_t follow_interval_ = 100;
};

}  // namespace cellsim
