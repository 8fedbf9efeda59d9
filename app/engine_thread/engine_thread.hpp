#pragma once
// EngineThread: runs a scene (a cellsim::Runner: protocol + health monitors) on its own std::thread and
// publishes an EngineFrame after every measurement interval through a triple buffer. The UI pushes commands
// and reads frames; it never touches the Runner, so no engine data is shared between threads.
//
//   EngineThread engine("assets/scenes/drying_cell.toml");
//   engine.push(cmd::SetParameter{"osmotic_transport", "external_potential_Pa", -3e5});
//   if (engine.refresh()) draw(engine.frame());   // newest frame, every UI frame
//   engine.frameShown();                          // paces Speed::Mode::StepsPerFrame
//
// Errors never end the thread: a scene that fails to load, or an exception from a step, is reported in
// EngineFrame::error and the engine waits for a reset or another scene. A failed health check pauses it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/engine_thread/command_queue.hpp"
#include "app/engine_thread/engine_frame.hpp"
#include "app/engine_thread/triple_buffer.hpp"
#include "engine/run/runner.hpp"

namespace cellsim::app {

class EngineThread {
public:
    // Starts the thread, which loads the scene file (with the accuracy preset, "" = the file's own settings)
    // and runs it (or waits paused when !start_running).
    explicit EngineThread(std::string scene_path, Speed speed = {}, bool start_running = true,
                          std::string accuracy_preset = {});
    ~EngineThread();  // stops after the current measurement interval and joins
    EngineThread(const EngineThread&) = delete;
    EngineThread& operator=(const EngineThread&) = delete;

    // UI side (any one thread).
    void push(Command command) { queue_.push(std::move(command)); }
    void frameShown();                       // one UI frame shown: StepsPerFrame runs its next batch
    // Compare mode: never step past this simulated time [s] (infinity: no limit). The window sets both
    // engines' limit just ahead of the slower one, so the two cells are shown at the same simulated time.
    void setTimeLimit(double time_s) {
        time_limit_s_.store(time_s, std::memory_order_relaxed);
        queue_.notify();
    }
    bool refresh() { return frames_.refresh(); }        // take the newest frame; true if it is new
    const EngineFrame& frame() const { return frames_.front(); }  // valid until the next refresh()

private:
    using Clock = std::chrono::steady_clock;

    // Everything below runs on the engine thread only.
    void run();
    void apply(const Command& command);
    void load(const std::string& path);
    void setParameter(const std::string& table, const std::string& key, double value, bool from_user);
    void reapplyHeld();
    bool chooseTarget(RunTarget& target);    // false: nothing to do now (the caller waits)
    void advanceOnce(const RunTarget& target);
    void recordHistory();
    void updateRates(bool force);
    void publish();
    void addNote(std::string note);

    CommandQueue queue_;
    TripleBuffer<EngineFrame> frames_;
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> frames_shown_{0};
    std::atomic<double> time_limit_s_{std::numeric_limits<double>::infinity()};

    std::string scene_path_;
    std::string accuracy_preset_;            // the user's accuracy preset for every load, "" = the file's own
    std::unique_ptr<Runner> runner_;
    std::uint64_t run_id_ = 0, serial_ = 0;
    bool running_ = true;
    bool paused_by_health_ = false;          // running_ was switched off by a failed health check
    Speed speed_;
    std::uint64_t step_goal_ = 0;            // run to this step, then wait (single step, steps per frame)
    bool has_goal_ = false;
    std::uint64_t frames_used_ = 0;          // frameShown() ticks already turned into step goals
    Clock::time_point realtime_anchor_wall_; // RealTime: wall clock and simulated time at the anchor
    double realtime_anchor_sim_s_ = 0;
    std::map<std::string, cmd::SetParameter> held_;  // "table.key" -> the user's value (effective, clamped)
    std::vector<std::string> notes_;
    std::size_t protocol_notes_seen_ = 0;
    std::string error_;
    RunHistory history_;
    std::size_t history_stride_ = 1, history_skipped_ = 0;
    // Rates: phase costs over the last publish interval, steps per second over the last half second.
    std::array<double, kPhaseCount> phase_seconds_at_publish_{};
    std::uint64_t step_at_publish_ = 0;
    std::array<double, kPhaseCount> phase_ms_per_step_{};
    Clock::time_point rate_wall_;
    std::uint64_t rate_step_ = 0;
    double steps_per_second_ = 0;
    Clock::time_point last_publish_;

    std::thread thread_;  // last: starts once everything it uses exists
};

}  // namespace cellsim::app
