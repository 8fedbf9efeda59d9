#include "app/engine_thread/engine_thread.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <type_traits>

#include "engine/scene/dried_recipe.hpp"
#include "engine/run/health.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/tissue_readout.hpp"
#include "engine/scene/presets.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim::app {
namespace {

constexpr std::size_t kMaxNotes = 6;            // the UI shows the last few clamp notes
constexpr std::size_t kMaxHistory = 2000;       // plot points kept per run before decimating
// Small scenes finish an interval in well under a millisecond; copying a frame each time would then cost
// more than the physics (DESIGN: speed that does not collapse at small particle counts). 200 Hz is still
// far above any display rate.
constexpr auto kMinPublishInterval = std::chrono::milliseconds(5);
constexpr auto kIdleWait = std::chrono::milliseconds(200);
constexpr double kRateWindow_s = 0.5;           // steps/s is measured over this much wall time
constexpr double kRealtimeMaxLag_s = 0.25;      // RealTime: forget a backlog older than this, don't race it

std::string keyOf(const std::string& table, const std::string& key) { return table + "." + key; }

}  // namespace

EngineThread::EngineThread(std::string scene_path, Speed speed, bool start_running, std::string accuracy_preset)
    : scene_path_(std::move(scene_path)), accuracy_preset_(std::move(accuracy_preset)), running_(start_running),
      speed_(speed),
      thread_([this] { run(); }) {}

EngineThread::~EngineThread() {
    stop_.store(true);
    queue_.notify();
    thread_.join();
}

void EngineThread::frameShown() {
    frames_shown_.fetch_add(1, std::memory_order_relaxed);
    queue_.notify();  // wakes a StepsPerFrame engine waiting for its next batch (harmless otherwise)
}

void EngineThread::run() {
    load(scene_path_);
    publish();
    while (!stop_.load()) {
        for (const Command& c : queue_.drain()) {
            try {
                apply(c);
            } catch (const std::exception& e) {  // never let a command end the thread
                error_ = e.what();
                running_ = false;
            }
        }
        if (stop_.load()) break;
        RunTarget target;
        if (!chooseTarget(target)) {
            updateRates(false);
            if (Clock::now() - last_publish_ >= kIdleWait) publish();  // keep rates and state current
            continue;
        }
        const bool batch = has_goal_;  // single steps and frame batches are shown as soon as they end
        try {
            advanceOnce(target);
        } catch (const std::exception& e) {
            error_ = std::string("engine stopped: ") + e.what();
            running_ = false;
            has_goal_ = false;
        }
        if (batch || !running_ || Clock::now() - last_publish_ >= kMinPublishInterval) publish();
    }
}

// Decides what the next advance() should aim for; waits (and returns false) when there is nothing to run.
bool EngineThread::chooseTarget(RunTarget& target) {
    if (!runner_ || !runner_->healthy()) {
        queue_.wait(kIdleWait);
        return false;
    }
    const Simulation& sim = runner_->sim();
    const std::uint64_t step = sim.world().step;
    const double dt = sim.world().dt_s;
    if (running_ && speed_.mode == Speed::Mode::StepsPerFrame && !has_goal_) {
        const std::uint64_t shown = frames_shown_.load(std::memory_order_relaxed);
        if (shown == frames_used_) {
            queue_.wait(kIdleWait);
            return false;
        }
        // One batch per frame noticed; a backlog is dropped rather than raced (the UI is what paces us).
        frames_used_ = shown;
        step_goal_ = step + std::max<std::uint64_t>(1, speed_.steps_per_frame);
        has_goal_ = true;
    }
    const double limit = time_limit_s_.load(std::memory_order_relaxed);
    if (has_goal_) {
        if (step >= step_goal_) {
            has_goal_ = false;
            return false;  // publish happened with the last advance; look again at commands
        }
        target.until_s = sim.world().time_s + static_cast<double>(step_goal_ - step) * dt;
        if (running_ && std::isfinite(limit)) {  // steps per frame in compare mode: no further than the other cell
            if (sim.world().time_s + 0.5 * dt > limit) {
                queue_.wait(std::chrono::milliseconds(2));
                return false;
            }
            target.until_s = std::min(target.until_s, limit);
        }
        return true;
    }
    if (!running_) {
        queue_.wait(kIdleWait);
        return false;
    }
    if (std::isfinite(limit)) {
        if (sim.world().time_s + 0.5 * dt > limit) {  // ahead of the other cell: wait for it
            queue_.wait(std::chrono::milliseconds(2));
            return false;
        }
        target.until_s = limit;
    }
    if (speed_.mode == Speed::Mode::RealTime) {
        const double factor = std::max(speed_.realtime_factor, 1e-15);
        const auto now = Clock::now();
        const double wall_s = std::chrono::duration<double>(now - realtime_anchor_wall_).count();
        double allowed_s = realtime_anchor_sim_s_ + factor * wall_s;
        const double t = sim.world().time_s;
        if (allowed_s - t > factor * kRealtimeMaxLag_s) {  // too slow to keep up: re-anchor, run flat out
            realtime_anchor_wall_ = now - std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(kRealtimeMaxLag_s));
            realtime_anchor_sim_s_ = t;
            allowed_s = t + factor * kRealtimeMaxLag_s;
        }
        if (allowed_s < t + dt) {  // ahead of the clock: sleep until one more step is due
            const double wait_s = std::min(0.05, (t + dt - allowed_s) / factor);
            queue_.wait(std::chrono::microseconds(static_cast<long long>(wait_s * 1e6) + 1));
            return false;
        }
        target.until_s = target.until_s >= 0 ? std::min(target.until_s, allowed_s) : allowed_s;
    }
    return true;  // FlatOut: an empty target is one measurement interval
}

void EngineThread::advanceOnce(const RunTarget& target) {
    const std::uint64_t before = runner_->sim().world().step;
    runner_->advance(target);
    // A time target a varying dt reaches in fewer steps than planned ends the batch, rather than spinning.
    if (runner_->sim().world().step == before) has_goal_ = false;
    reapplyHeld();
    recordHistory();
    updateRates(false);
    if (!runner_->healthy()) {  // pause and show the diagnosis (DESIGN lesson 7)
        paused_by_health_ = running_;
        running_ = false;
        has_goal_ = false;
    }
    if (has_goal_ && runner_->sim().world().step >= step_goal_) has_goal_ = false;
}

void EngineThread::apply(const Command& command) {
    std::visit(
        [this](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, cmd::SetParameter>) {
                setParameter(c.table, c.key, c.value, true);
            } else if constexpr (std::is_same_v<T, cmd::SetRunning>) {
                running_ = c.running;
                paused_by_health_ = false;
                has_goal_ = false;
                realtime_anchor_wall_ = Clock::now();
                if (runner_) realtime_anchor_sim_s_ = runner_->sim().world().time_s;
                frames_used_ = frames_shown_.load(std::memory_order_relaxed);
                if (running_ && runner_ && !runner_->healthy())
                    addNote("a health check failed: reset (R) to start again");
            } else if constexpr (std::is_same_v<T, cmd::Step>) {
                if (runner_ && runner_->healthy()) {
                    running_ = false;
                    step_goal_ = runner_->sim().world().step + std::max<std::uint64_t>(1, c.steps);
                    has_goal_ = true;
                }
            } else if constexpr (std::is_same_v<T, cmd::Reset>) {
                load(scene_path_);
            } else if constexpr (std::is_same_v<T, cmd::LoadScene>) {
                load(c.path);
            } else if constexpr (std::is_same_v<T, cmd::SetSpeed>) {
                speed_ = c.speed;
                has_goal_ = false;
                realtime_anchor_wall_ = Clock::now();
                if (runner_) realtime_anchor_sim_s_ = runner_->sim().world().time_s;
                frames_used_ = frames_shown_.load(std::memory_order_relaxed);
            } else if constexpr (std::is_same_v<T, cmd::ReleaseHeld>) {
                held_.clear();
            } else if constexpr (std::is_same_v<T, cmd::SetAccuracyPreset>) {
                accuracy_preset_ = c.name;
                load(scene_path_);
            }
        },
        command);
    publish();  // show the effect of a command at once, even while paused
}

void EngineThread::load(const std::string& path) {
    scene_path_ = path;
    ++run_id_;
    runner_.reset();
    error_.clear();
    notes_.clear();
    held_.clear();
    history_ = {};
    history_stride_ = 1;
    history_skipped_ = 0;
    protocol_notes_seen_ = 0;
    has_goal_ = false;
    // A pause the health monitors imposed ends with the run it belonged to; the user's own pause stays.
    if (paused_by_health_) running_ = true;
    paused_by_health_ = false;
    try {
        Scene scene = loadScene(path);
        if (!accuracy_preset_.empty()) {
            try {
                Scene with_preset = scene;  // applyPreset may stop half way: the file's own scene stays intact
                applyPreset(with_preset, accuracy_preset_);
                scene = std::move(with_preset);
            } catch (const InputError& e) {  // e.g. a scene without fluid has no resolution to scale
                addNote("accuracy preset '" + accuracy_preset_ + "' does not apply here (" + e.what() +
                        "): the scene runs with its own settings");
            }
        }
        runner_ = std::make_unique<Runner>(std::move(scene));
        // The app never saves the last good state; capturing it at every measurement would only cost time.
        runner_->keepLastGoodState(false);
    } catch (const std::exception& e) {  // InputError from a bad scene, or anything else from setup
        runner_.reset();
        error_ = e.what();
        running_ = false;
        return;
    }
    const Simulation& sim = runner_->sim();
    phase_seconds_at_publish_ = sim.phaseSeconds();
    step_at_publish_ = rate_step_ = sim.world().step;
    rate_wall_ = realtime_anchor_wall_ = Clock::now();
    realtime_anchor_sim_s_ = sim.world().time_s;
    phase_ms_per_step_ = {};
    steps_per_second_ = 0;
    recordHistory();
}

void EngineThread::setParameter(const std::string& table, const std::string& key, double value, bool from_user) {
    if (!runner_) return;
    try {
        const std::string note = runner_->sim().setParameter(table, key, value);
        if (from_user) {
            if (!note.empty()) addNote(note);
            // Hold what the user chose against the scene's protocol stages (which would otherwise ramp it
            // away at the next stage); keep the effective, clamped value so re-applying it is silent.
            held_[keyOf(table, key)] = cmd::SetParameter{table, key, runner_->sim().parameter(table, key)};
        }
    } catch (const InputError& e) {  // unknown table or key: the scene does not have this effect
        if (from_user) addNote(e.what());
    }
}

void EngineThread::reapplyHeld() {
    for (const auto& [name, p] : held_)
        if (runner_->sim().parameter(p.table, p.key) != p.value) setParameter(p.table, p.key, p.value, false);
}

void EngineThread::recordHistory() {
    const Measurements& m = runner_->last();
    if (!history_.time_s.empty() && m.time_s <= history_.time_s.back()) return;
    if (++history_skipped_ < history_stride_) return;
    history_skipped_ = 0;
    history_.time_s.push_back(m.time_s);
    history_.turgor_Pa.push_back(m.turgor_Pa);
    history_.mass_kg.push_back(m.mass_kg);
    history_.area_m2.push_back(m.area_m2);
    if (runner_->sim().world().cell_surface.size() > 1) {  // a tissue: surface and inner cells apart
        double sum[2] = {0, 0};
        int count[2] = {0, 0};
        for (const CellReading& c : readCells(runner_->sim().world(), runner_->protocol().freshCellWater())) {
            sum[c.surface ? 1 : 0] += c.moisture_ratio;
            ++count[c.surface ? 1 : 0];
        }
        const double nan = std::numeric_limits<double>::quiet_NaN();
        history_.inner_moisture.push_back(count[0] ? sum[0] / count[0] : nan);
        history_.surface_moisture.push_back(count[1] ? sum[1] / count[1] : nan);
    }
    if (history_.size() > kMaxHistory) {  // keep every other point and sample half as often from now on
        auto halve = [](std::vector<double>& v) {
            std::size_t j = 0;
            for (std::size_t i = 0; i < v.size(); i += 2) v[j++] = v[i];
            v.resize(j);
        };
        halve(history_.time_s);
        halve(history_.turgor_Pa);
        halve(history_.mass_kg);
        halve(history_.area_m2);
        halve(history_.surface_moisture);
        halve(history_.inner_moisture);
        history_stride_ *= 2;
    }
}

void EngineThread::updateRates(bool force) {
    if (!runner_) return;
    const auto now = Clock::now();
    const double wall_s = std::chrono::duration<double>(now - rate_wall_).count();
    if (!force && wall_s < kRateWindow_s) return;
    const std::uint64_t step = runner_->sim().world().step;
    steps_per_second_ = wall_s > 0 ? static_cast<double>(step - rate_step_) / wall_s : 0;
    rate_wall_ = now;
    rate_step_ = step;
}

void EngineThread::addNote(std::string note) {
    notes_.push_back(std::move(note));
    if (notes_.size() > kMaxNotes) notes_.erase(notes_.begin());
}

void EngineThread::publish() {
    EngineFrame& f = frames_.back();
    f.serial = ++serial_;
    f.run_id = run_id_;
    f.running = running_ && runner_ && runner_->healthy();
    f.speed = speed_;
    f.error = error_;
    f.scene_path = scene_path_;
    f.accuracy_choice = accuracy_preset_;
    f.steps_per_second = steps_per_second_;
    f.held.clear();
    for (const auto& [name, p] : held_) f.held.push_back(name);
    last_publish_ = Clock::now();

    if (!runner_) {
        f.has_scene = false;
        f.scene_name = f.scene_category = f.scene_description = "";
        f.effects.clear();
        f.live_parameters.clear();
        f.accuracy_preset.clear();
        f.dried_recipe_missing.clear();
        f.snapshot = Snapshot{};
        f.measurements = Measurements{};
        f.budget = StepBudget{};
        f.phase_ms_per_step = {};
        f.water_balance_rel = 0;
        f.healthy = true;
        f.failed_check = f.health_message = "";
        f.stage_index = f.stage_count = 0;
        f.stage_label = "";
        f.fresh = FreshReference{};
        f.moisture_ratio = f.area_ratio = 0;
        f.history = RunHistory{};
        f.notes = notes_;
        frames_.publish();
        return;
    }

    const Simulation& sim = runner_->sim();
    const Scene& scene = sim.scene();
    const Protocol& protocol = runner_->protocol();
    for (std::size_t i = protocol_notes_seen_; i < protocol.notes().size(); ++i) addNote(protocol.notes()[i]);
    protocol_notes_seen_ = protocol.notes().size();

    f.has_scene = true;
    f.scene_name = scene.name;
    f.scene_category = scene.category;
    f.scene_description = scene.description;
    f.accuracy_preset = scene.preset;
    f.effects = scene.effects;
    f.dried_recipe_missing = driedRecipeMissing(scene);
    f.live_parameters.clear();
    for (const std::string& effect : scene.effects) {
        const EffectInfo* info = findEffect(effect);
        if (!info) continue;
        for (const ParamSpec& spec : info->params)
            if (spec.live && spec.type == ParamType::Real)
                f.live_parameters.push_back({effect, spec.key, sim.parameter(effect, spec.key)});
    }

    // Cost per step of each phase since the last publish.
    const std::uint64_t step = sim.world().step;
    if (step > step_at_publish_) {
        const double steps = static_cast<double>(step - step_at_publish_);
        for (int p = 0; p < kPhaseCount; ++p)
            f.phase_ms_per_step[p] = phase_ms_per_step_[p] =
                1e3 * (sim.phaseSeconds()[p] - phase_seconds_at_publish_[p]) / steps;
        phase_seconds_at_publish_ = sim.phaseSeconds();
        step_at_publish_ = step;
    } else {
        f.phase_ms_per_step = phase_ms_per_step_;
    }

    f.measurements = runner_->last();
    f.budget = sim.stepBudget();
    f.water_balance_rel = f.measurements.water_balance_rel;
    f.fresh = protocol.fresh();
    f.moisture_ratio = f.fresh.valid && f.fresh.mass_kg > 0 ? f.measurements.mass_kg / f.fresh.mass_kg : 0;
    f.area_ratio = f.fresh.valid && f.fresh.area_m2 > 0 ? f.measurements.area_m2 / f.fresh.area_m2 : 0;
    f.stage_count = scene.stages.size();
    f.stage_index = protocol.stageIndex();
    f.stage_label = f.stage_index < scene.stages.size() ? scene.stages[f.stage_index].label : "";

    f.snapshot = runner_->snapshot();  // with a tissue's cells (each its own X_i/X0_i) and bonds
    f.snapshot.moisture_ratio = f.fresh.valid ? f.moisture_ratio : 1.0;
    f.snapshot.area_ratio = f.fresh.valid ? f.area_ratio : 1.0;
    const HealthReport& failure = runner_->failure();
    f.healthy = failure.ok;
    f.snapshot.healthy = failure.ok;
    if (failure.ok) {
        f.failed_check = f.health_message = "";
    } else {
        f.failed_check = monitorName(failure.failed);
        f.health_message = failure.message;
        // The picture names the check only: the full diagnosis is long and is shown beside it by the UI.
        f.snapshot.health_message = f.failed_check;
        f.snapshot.flagged_fluid = failure.fluid;
        f.snapshot.flagged_wall = failure.wall;
    }
    f.history = history_;
    f.notes = notes_;
    frames_.publish();
}

}  // namespace cellsim::app
