#include "engine/run/protocol.hpp"

#include <algorithm>
#include <chrono>

#include "engine/core/cell_view.hpp"
#include "engine/core/tissue_readout.hpp"

namespace cellsim {

Protocol::Protocol(Simulation& sim)
    : sim_(sim), sample_steps_(static_cast<std::uint64_t>(sim.scene().table("numerics").integer("sample_interval_steps"))),
      detector_(sim.scene().table("steady_state"), sim.world().has_transport) {
    last_ = sim_.measure();
}

void Protocol::beginStage() {
    const Stage& st = stages()[stage_];
    stage_started_ = true;
    stage_start_s_ = sim_.world().time_s;
    stage_wall_start_ = std::chrono::steady_clock::now();
    detector_.reset();
    ramp_from_.clear();
    for (const ParamChange& c : st.changes) {
        ramp_from_.push_back(sim_.parameter(c.table, c.key));
        const ParamSet& ps = sim_.scene().table(c.table);
        const bool numeric = ps.specs()[static_cast<std::size_t>(ps.indexOf(c.key))].type == ParamType::Real;
        // Words and switches change at once; numbers ramp when the stage asks for a ramp.
        if (!numeric || st.ramp_s <= 0) {
            const std::string note = sim_.setParameter(c.table, c.key, c.value);
            if (!note.empty()) notes_.push_back(note);
        }
    }
}

void Protocol::applyRamp(double fraction) {
    const Stage& st = stages()[stage_];
    for (std::size_t i = 0; i < st.changes.size(); ++i) {
        const ParamChange& c = st.changes[i];
        const ParamSet& ps = sim_.scene().table(c.table);
        if (ps.specs()[static_cast<std::size_t>(ps.indexOf(c.key))].type != ParamType::Real) continue;
        const double v = ramp_from_[i] + fraction * (c.value - ramp_from_[i]);
        const std::string note = sim_.setParameter(c.table, c.key, v);
        if (!note.empty() && fraction >= 1.0) notes_.push_back(note);
    }
}

void Protocol::endStage(bool steady) {
    const Stage& st = stages()[stage_];
    StageRecord r;
    r.index = stage_;
    r.label = st.label;
    r.start_s = stage_start_s_;
    r.end_s = sim_.world().time_s;
    r.steady = steady;
    r.fresh_reference = st.fresh_reference;
    r.sweep_state = st.sweep_state;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_wall_start_).count();
    r.end = last_;
    r.shape = measureShape(sim_.world(), sim_.world().contact_r0_m);
    records_.push_back(r);
    if (st.fresh_reference) {
        fresh_.valid = true;
        fresh_.mass_kg = last_.mass_kg;
        fresh_.area_m2 = last_.area_m2;
        fresh_.perimeter_m = last_.perimeter_m;
        fresh_.hull_perimeter_m = last_.hull_perimeter_m;
        fresh_.d_eq_m = last_.d_eq_m;
        fresh_.d_feret_m = last_.d_feret_m;
        fresh_cell_water_kg_.clear();
        if (isTissue(sim_.world())) fresh_cell_water_kg_ = cellWater(sim_.world());
    }
    ++stage_;
    stage_started_ = false;
}

bool Protocol::holding() const {
    if (done() || !stage_started_) return false;
    const double ramp_s = stages()[stage_].ramp_s;
    return ramp_s <= 0 || sim_.world().time_s - stage_start_s_ >= ramp_s;
}

double Protocol::stageWallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_wall_start_).count();
}

void Protocol::serialize(StateArchive& ar) {
    std::uint64_t stage = stage_;
    ar.io(stage);
    stage_ = stage;
    ar.io(stage_started_);
    ar.io(stage_start_s_);
    ar.io(ramp_from_);
    detector_.serialize(ar);
    ar.ioPod(last_);
    std::uint64_t n = records_.size();
    ar.io(n);
    records_.resize(n);
    for (auto& r : records_) {
        std::uint64_t idx = r.index;
        ar.io(idx);
        r.index = idx;
        ar.io(r.label);
        ar.io(r.start_s);
        ar.io(r.end_s);
        ar.io(r.steady);
        ar.io(r.fresh_reference);
        ar.io(r.sweep_state);
        ar.io(r.wall_s);
        ar.ioPod(r.end);
        ar.ioPod(r.shape);
    }
    ar.ioPod(fresh_);
    std::uint64_t nn = notes_.size();
    ar.io(nn);
    notes_.resize(nn);
    for (auto& s : notes_) ar.io(s);
}

bool Protocol::advance(std::uint64_t max_steps) {
    if (done()) return false;
    if (!stage_started_) beginStage();
    const Stage& st = stages()[stage_];
    // Samples fall on fixed steps (multiples of the interval since the scene began), whatever the caller's
    // stopping time, so a run continued from a saved state follows exactly the same schedule.
    const std::uint64_t to_sample = sample_steps_ - sim_.world().step % sample_steps_;
    sim_.run(std::min(to_sample, max_steps));
    just_sampled_ = sim_.world().step % sample_steps_ == 0;
    if (!just_sampled_) return true;
    const double elapsed = sim_.world().time_s - stage_start_s_;
    const bool ramping = st.ramp_s > 0 && elapsed < st.ramp_s;
    if (st.ramp_s > 0) applyRamp(std::min(1.0, elapsed / st.ramp_s));
    last_ = sim_.measure();
    // The steady test starts only once the ramp is complete: a ramp is a moving target.
    const bool steady = !ramping && detector_.add(last_);
    if (st.until_steady && steady) endStage(true);
    else if (elapsed >= st.duration_s * (1 - 1e-12)) endStage(false);
    return !done();
}

}  // namespace cellsim
