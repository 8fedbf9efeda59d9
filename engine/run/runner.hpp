#pragma once
// A scene run with its protocol and health monitors: the loop shared by `cellsim run`, the sweep, the app's
// engine thread and the tests. It advances one measurement at a time, checks health at each, and keeps the
// last good state so a run that goes unstable can stop with a diagnosis and save what it had.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/run/health.hpp"
#include "engine/run/protocol.hpp"
#include "engine/run/scene_record.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

struct RunTarget {
    double until_s = -1;          // stop at this simulated time since the scene began, or
    bool protocol_end = false;    // run until every stage has ended
    bool reached(const Simulation& sim, const Protocol& p) const;
    std::uint64_t stepsLeft(const Simulation& sim) const;  // at the current dt
};

class Runner {
public:
    explicit Runner(Scene scene, SimulationOptions options = {});

    // One measurement interval (or up to the target); false once the target is reached or health failed.
    bool advance(const RunTarget& target);

    Simulation& sim() { return sim_; }
    const Simulation& sim() const { return sim_; }
    Protocol& protocol() { return protocol_; }
    const Protocol& protocol() const { return protocol_; }
    const Measurements& last() const { return last_; }           // the newest healthy measurement
    // The simulation's snapshot with X/X0 and A/A0 (when the fresh reference is known), a tissue's cells
    // (each with its own X/X0) and lamella bonds, and, after a failed health check, the offending particles
    // flagged.
    Snapshot snapshot() const;
    bool healthy() const { return failure_.ok; }
    const HealthReport& failure() const { return failure_; }
    const HealthRecord& health() const { return record_; }
    const std::vector<std::uint8_t>& lastGoodState() const { return last_good_; }
    void keepLastGoodState(bool keep) { keep_last_good_ = keep; }
    // Continue from a state file (same scene); the clock and step count continue from it.
    void load(const std::string& path);
    void loadBytes(std::vector<std::uint8_t> bytes, const std::string& source);  // a state file's bytes
    void save(const std::string& path);
    // After a load: the record of the scene the state was saved from (none from a format 4 state file).
    const std::optional<SceneRecord>& savedScene() const { return saved_scene_; }
    // A live parameter change (Simulation::setParameter: clamped, the note returned) between two intervals; the
    // newest measurement and the last good state then include it.
    std::string setParameter(const std::string& table, const std::string& key, double value);
    // The whole run as bytes (simulation, protocol, health record), and a run continued from such bytes: a
    // copy that goes on exactly as the original would (same scene).
    std::vector<std::uint8_t> capture();
    void loadCapture(std::vector<std::uint8_t> payload, const std::string& source);

private:
    void afterLoad(const std::string& source);  // the step budget check and a fresh measurement

    Simulation sim_;
    Protocol protocol_;
    bool allow_unstable_dt_;
    HealthLimits limits_;
    std::string scene_record_;  // sceneRecordText of the scene, made once: the scene of a run does not change
    HealthRecord record_;
    HealthReport failure_;
    Measurements last_;
    bool keep_last_good_ = true;
    std::vector<std::uint8_t> last_good_;
    std::optional<SceneRecord> saved_scene_;
};

}  // namespace cellsim
