#pragma once
// Runs a scene's stages: applies each stage's parameter changes (at once, or ramped linearly), measures every
// sample interval, ends a stage at steady state (MODEL §6.3) or after its duration, records the state at the
// end of each stage, and captures the fresh reference (X0, A0, D0, P0; MODEL §4.1).
#include <chrono>
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/shape_metrics.hpp"
#include "engine/step/simulation.hpp"
#include "engine/run/steady_state.hpp"

namespace cellsim {

struct StageRecord {
    std::size_t index = 0;
    std::string label;
    double start_s = 0, end_s = 0;  // simulated time [s]
    bool steady = false;            // ended by the steady test (not by its time limit)
    bool fresh_reference = false;   // the stage defines the fresh reference
    bool sweep_state = false;       // the stage is a point of a drying sweep
    double wall_s = 0;              // wall-clock time the stage took [s] (the last stage of a per-case run: all)
    Measurements end;               // state at its end
    ShapeMetrics shape;             // soundness of the shape at its end (MODEL §4.4)
};

struct FreshReference {
    bool valid = false;
    double mass_kg = 0, area_m2 = 0, perimeter_m = 0, hull_perimeter_m = 0, d_eq_m = 0, d_feret_m = 0;
};

class Protocol {
public:
    explicit Protocol(Simulation& sim);

    // Advance by one sample interval (at most max_steps steps). Returns false once every stage has ended.
    bool advance(std::uint64_t max_steps = ~0ull);
    bool done() const { return stage_ >= stages().size(); }

    const Measurements& last() const { return last_; }
    bool justSampled() const { return just_sampled_; }  // the last advance() ended on a measurement
    bool steady() const { return detector_.steady(); }
    std::size_t stageIndex() const { return stage_; }
    const std::vector<StageRecord>& records() const { return records_; }
    const FreshReference& fresh() const { return fresh_; }
    // Each cell's water at the fresh reference [kg], in cell order (empty before it, and for a single cell).
    const std::vector<double>& freshCellWater() const { return fresh_cell_water_kg_; }
    // That list in a state file (format 6 on; at the payload's end, so the earlier formats' layout stands).
    void serializeFreshCellWater(StateArchive& ar) { ar.io(fresh_cell_water_kg_); }
    const std::vector<std::string>& notes() const { return notes_; }  // clamps and other warnings
    std::uint64_t sampleSteps() const { return sample_steps_; }
    void serialize(StateArchive& ar);  // stage, ramp origin, steady window, records (state files)

    // The current stage has started and its ramp (if any) is complete: the steady test is running.
    bool holding() const;
    bool stageStarted() const { return stage_started_; }  // the current stage's changes have begun
    double stageWallSeconds() const;  // wall-clock time since the current stage began here [s]
    // End the current stage now, recorded as not steady (a branch of the run holds it to its end instead).
    void endStageNow() { endStage(false); }

private:
    const std::vector<Stage>& stages() const { return sim_.scene().stages; }
    void beginStage();
    void applyRamp(double fraction);
    void endStage(bool steady);

    Simulation& sim_;
    std::uint64_t sample_steps_;
    std::size_t stage_ = 0;
    bool stage_started_ = false;
    bool just_sampled_ = false;
    double stage_start_s_ = 0;
    std::chrono::steady_clock::time_point stage_wall_start_ = std::chrono::steady_clock::now();
    std::vector<double> ramp_from_;  // values at the stage start, per change
    SteadyStateDetector detector_;
    Measurements last_;
    std::vector<StageRecord> records_;
    FreshReference fresh_;
    std::vector<double> fresh_cell_water_kg_;
    std::vector<std::string> notes_;
};

}  // namespace cellsim
