#include "engine/run/runner.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "engine/core/cell_view.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/tissue_readout.hpp"

#include "engine/run/state_file.hpp"

namespace cellsim {

bool RunTarget::reached(const Simulation& sim, const Protocol& p) const {
    if (protocol_end && p.done()) return true;
    // Reached when one more step would overshoot the target by more than half a step.
    return until_s >= 0 && sim.world().time_s >= until_s - 0.5 * sim.world().dt_s;
}

std::uint64_t RunTarget::stepsLeft(const Simulation& sim) const {
    if (until_s < 0) return ~0ull;
    const double left = (until_s - sim.world().time_s) / sim.world().dt_s;
    return left < 1 ? 1 : static_cast<std::uint64_t>(std::llround(left));
}

Runner::Runner(Scene scene, SimulationOptions options)
    : sim_(std::move(scene), options), protocol_(sim_), allow_unstable_dt_(options.allow_unstable_dt),
      limits_(HealthLimits::fromTable(sim_.scene().table("health"),
                                      std::sqrt(sim_.world().bulk_modulus_Pa / sim_.world().rest_density_kg_m3))),
      scene_record_(sceneRecordText(sim_.scene())) {
    last_ = sim_.measure();
    if (keep_last_good_) last_good_ = captureState(sim_, protocol_, record_, std::move(last_good_), &scene_record_);
}

void Runner::load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open state file");
    loadBytes(std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path);
}

void Runner::loadBytes(std::vector<std::uint8_t> bytes, const std::string& path) {
    saved_scene_ = loadStateBytes(std::move(bytes), path, sim_, protocol_, record_);
    afterLoad(path);
}

std::vector<std::uint8_t> Runner::capture() { return captureState(sim_, protocol_, record_, {}, &scene_record_); }

void Runner::loadCapture(std::vector<std::uint8_t> payload, const std::string& source) {
    saved_scene_ = loadStatePayload(std::move(payload), source, sim_, protocol_, record_);
    afterLoad(source);
}

void Runner::afterLoad(const std::string& path) {
    const StepBudget b = sim_.stepBudget();
    if (b.dt_s > b.limit_s && !allow_unstable_dt_)
        throw InputError(path + ": the saved time step " + std::to_string(b.dt_s) + " s exceeds the stability limit " +
                         std::to_string(b.limit_s) + " s (" + b.binding + ")");
    last_ = sim_.measure();
    if (keep_last_good_) last_good_ = captureState(sim_, protocol_, record_, std::move(last_good_), &scene_record_);
}

Snapshot Runner::snapshot() const {
    Snapshot s = sim_.snapshot();
    const FreshReference& fresh = protocol_.fresh();
    if (fresh.valid) {
        s.moisture_ratio = s.fluid_mass_total_kg / fresh.mass_kg;
        s.area_ratio = s.area_m2 / fresh.area_m2;
    }
    const World& world = sim_.world();
    if (isTissue(world)) {
        s.fluid_cell_start = world.fluid.cell_start;
        for (const CellReading& c : readCells(world, protocol_.freshCellWater())) {
            Snapshot::CellReadout r;
            r.moisture_ratio = c.moisture_ratio;
            r.turgor_Pa = c.m.turgor_Pa;
            r.osmotic_Pa = c.osmotic_Pa;
            r.area_m2 = c.m.area_m2;
            r.centre_x_m = c.centre_x_m;
            r.centre_y_m = c.centre_y_m;
            r.surface = c.surface;
            s.cells.push_back(r);
        }
        for (const World::LamellaBond& b : world.lamella_bonds) {
            s.bond_bead_a.push_back(b.a);
            s.bond_bead_b.push_back(b.b);
            s.bond_broken.push_back(b.broken ? 1 : 0);
        }
    }
    s.healthy = failure_.ok;
    if (!failure_.ok) {
        s.health_message = failure_.message;
        s.flagged_fluid = failure_.fluid;
        s.flagged_wall = failure_.wall;
    }
    return s;
}

std::string Runner::setParameter(const std::string& table, const std::string& key, double value) {
    std::string note = sim_.setParameter(table, key, value);
    last_ = sim_.measure();
    if (keep_last_good_) last_good_ = captureState(sim_, protocol_, record_, std::move(last_good_), &scene_record_);
    return note;
}

void Runner::save(const std::string& path) { saveState(path, sim_, protocol_, record_, &scene_record_); }

bool Runner::advance(const RunTarget& target) {
    if (!failure_.ok || target.reached(sim_, protocol_)) return false;
    const std::uint64_t left = target.stepsLeft(sim_);
    bool sampled = false;
    try {
        if (!protocol_.done()) {
            protocol_.advance(left);
            sampled = protocol_.justSampled();
        } else {
            // After the last stage the scene goes on with its final settings, on the same sample grid.
            const std::uint64_t n = protocol_.sampleSteps() - sim_.world().step % protocol_.sampleSteps();
            sim_.run(std::min(n, left));
        }
    } catch (const NumericalFault& fault) {
        // The state blew up between two checks: report it like a failed check; the last good state is kept.
        failure_ = HealthReport{};
        failure_.ok = false;
        failure_.failed = Monitor::Finite;
        failure_.fluid = fault.fluid_particles;
        failure_.wall = fault.wall_beads;
        failure_.message = "health check 'finite' failed near step " + std::to_string(sim_.world().step) + ": " +
                           fault.what();
        return false;
    }
    const Measurements m = sampled ? protocol_.last() : sim_.measure();
    // The record counts the fixed sample grid only, so a run continued from a saved state reports the same.
    const bool on_grid = sim_.world().step % protocol_.sampleSteps() == 0;
    // The shape monitors at every shape_check_interval-th point of the sample grid (by step number, so a
    // continued run checks the same steps).
    const std::uint64_t grid_index = sim_.world().step / protocol_.sampleSteps();
    ShapeMetrics shape;
    const bool shape_due = on_grid && limits_.shape_check_interval > 0 &&
                           grid_index % static_cast<std::uint64_t>(limits_.shape_check_interval) == 0 &&
                           (limits_.max_void_fraction > 0 || limits_.min_lobe_particles > 0);
    if (shape_due) shape = measureShape(sim_.world(), sim_.world().contact_r0_m);
    const HealthReport r = checkHealth(sim_.world(), m, limits_, shape_due ? &shape : nullptr);
    if (on_grid) record_.add(r);
    if (!r.ok) {
        failure_ = r;
        return false;
    }
    last_ = m;
    if (keep_last_good_ && on_grid)
        last_good_ = captureState(sim_, protocol_, record_, std::move(last_good_), &scene_record_);
    return !target.reached(sim_, protocol_);
}

}  // namespace cellsim
