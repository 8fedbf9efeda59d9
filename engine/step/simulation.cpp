#include "engine/step/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "engine/core/input_error.hpp"
#include "engine/scene/setup.hpp"
#include "engine/core/world_state.hpp"

namespace cellsim {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// numerics.threads = 0: two threads from this many fluid particles on. Below it a step is short enough that a
// descheduled thread (sweeps, the app's UI share the machine) costs more than the split gains
// (docs/performance.md).
constexpr std::size_t kAutoThreadsMinFluid = 2000;

int threadsFor(int requested, std::size_t n_fluid) {
    if (requested > 0) return requested;
    const unsigned cores = std::thread::hardware_concurrency();
    return (n_fluid >= kAutoThreadsMinFluid && cores >= 2) ? 2 : 1;
}

// The smallest value a scene may give numerics.KEY (its spec's range).
double numericsSpecMin(const std::string& key) {
    for (const auto& [name, specs] : coreTables())
        if (name == "numerics")
            for (const auto& s : *specs)
                if (s.key == key) return s.min;
    return 0;
}

std::string formatLimits(const StepBudget& b) {
    std::ostringstream o;
    o.precision(3);
    for (std::size_t i = 0; i < b.limits.size(); ++i)
        o << (i ? "; " : "") << b.limits[i].what << ": " << b.limits[i].dt_s << " s";
    return o.str();
}
}  // namespace

Simulation::Simulation(Scene scene, SimulationOptions options)
    : scene_(std::move(scene)), options_(options),
      neighbours_(0.0) {
    world_ = buildWorld(scene_);
    // The virtual beads of the initial wall (each step recomputes them): the state before the first step is then
    // complete, so a last good state captured there loads like any other.
    updateVirtualBeads(world_);
    neighbours_ = NeighbourSearch(scene_.table("numerics").real("neighbour_skin_ratio") * world_.smoothing_length_m);
    // Construct only the listed effects, in registry order (= execution order within a phase).
    for (const EffectInfo& info : effectRegistry()) {
        if (!scene_.hasEffect(info.name)) continue;
        const std::size_t idx = effects_.size();
        effects_.push_back(info.make(scene_.table(info.name)));
        effect_names_.push_back(info.name);
        effect_stats_.push_back({info.name, 0, 0.0});
        for (int p = 0; p < kPhaseCount; ++p)
            if (info.phases & phaseBit(static_cast<Phase>(p))) phase_lists_[static_cast<std::size_t>(p)].push_back(idx);
    }
    configureAll();
    const ParamSet& num = scene_.table("numerics");
    follow_limit_ = num.choice("dt_mode") == "follow_limit";
    dt_max_s_ = num.real("dt_s");
    dt_safety_ = num.real("dt_safety");
    follow_interval_ = static_cast<std::uint64_t>(num.integer("sample_interval_steps"));
    if (const int threads = threadsFor(num.integer("threads"), world_.fluid.size()); threads > 1)
        pool_ = std::make_unique<WorkerPool>(threads);
    world_.pool = pool_.get();
    if (follow_limit_) world_.dt_s = world_.dt_prev_s = followedStep();
    const StepBudget b = stepBudget();
    const double dt_floor_s = numericsSpecMin("dt_s");
    if (!(b.limit_s >= dt_floor_s)) {
        // A stability limit below the smallest time step a scene may set: the run could never advance.
        const ParamSet& g = scene_.table("geometry");
        std::ostringstream o;
        o.precision(3);
        o << scene_.where("geometry", world_.fluid.size() == 0 ? "fluid_particles" : "fluid_spacing_m")
          << ": the stability limit " << b.limit_s << " s (" << b.binding << ", smoothing length "
          << world_.smoothing_length_m << " m from " << world_.fluid.size() << " fluid particles, spacing "
          << world_.fluid_spacing_m << " m) is below the smallest time step " << dt_floor_s
          << " s, so the run cannot advance; expected a lattice of at least one particle"
          << (g.real("fluid_spacing_m") > 0 ? " and a larger fluid_spacing_m" : "")
          << ", or no fluid effects with fluid_particles = 0";
        throw InputError(o.str());
    }
    if (world_.dt_s > b.limit_s && !options_.allow_unstable_dt) {
        std::ostringstream o;
        o.precision(3);
        o << scene_.where("numerics", "dt_s") << ": " << world_.dt_s << " s exceeds the stability limit "
          << b.limit_s << " s set by " << b.binding << " (" << formatLimits(b) << "); expected dt_s <= " << b.limit_s
          << " s";
        throw InputError(o.str());
    }
}

void Simulation::configureEffects() {
    world_.request = NeighbourRequest{};
    world_.pair_terms = FluidPairTerms{};
    for (auto& e : effects_) e->configure(world_);
}

void Simulation::configureAll() {
    configureEffects();
    neighbours_.forceRebuild();
}

double Simulation::followedStep() const { return std::min(dt_max_s_, dt_safety_ * stepBudget().limit_s); }

StepBudget Simulation::stepBudget() const {
    StepBudget b;
    b.dt_s = world_.dt_s;
    b.limit_s = std::numeric_limits<double>::infinity();
    b.binding = "nothing";
    for (const auto& e : effects_) {
        const StepLimit l = e->stepLimit(world_);
        if (!std::isfinite(l.dt_s)) continue;
        b.limits.push_back(l);
        if (l.dt_s < b.limit_s) {
            b.limit_s = l.dt_s;
            b.binding = l.what;
        }
    }
    return b;
}

void Simulation::step() {
        // The phase and effect timings (the bench's profile, the app's) sample one step in kTimingStride, scaled up:
    // reading the clock around every effect of every step costs a few per cent of a small step. Timing never
    // touches the physics.
    constexpr std::uint64_t kTimingStride = 16;
    const bool timed = world_.step % kTimingStride == 0;
    const double weight = static_cast<double>(kTimingStride);
    auto start = [&] { return timed ? Clock::now() : Clock::time_point{}; };
    auto elapsed = [&](Clock::time_point t0) { return timed ? weight * secondsSince(t0) : 0.0; };
    auto add = [&](double& total, Clock::time_point t0) { total += elapsed(t0); };
    auto runPhase = [&](Phase p) {
        const auto t0 = start();
        for (std::size_t idx : phase_lists_[static_cast<std::size_t>(p)]) {
            const auto te = start();
            effects_[idx]->run(p, world_);
            effect_stats_[idx].calls++;
            add(effect_stats_[idx].seconds, te);
        }
        add(phase_seconds_[static_cast<std::size_t>(p)], t0);
    };

    runPhase(Phase::Predict);
    {
        const auto t0 = start();
        neighbours_.update(world_);
        add(phase_seconds_[static_cast<std::size_t>(Phase::Neighbours)], t0);
    }
    auto& f = world_.fluid;
    // Split like every per-particle loop, so each half of the arrays stays in its thread's cache.
    WorkerPool::forRanges(pool_.get(), f.size(), [&](std::size_t a0, std::size_t a1) {
        std::fill(f.fx.begin() + static_cast<std::ptrdiff_t>(a0), f.fx.begin() + static_cast<std::ptrdiff_t>(a1), 0.0);
        std::fill(f.fy.begin() + static_cast<std::ptrdiff_t>(a0), f.fy.begin() + static_cast<std::ptrdiff_t>(a1), 0.0);
        std::fill(f.drho.begin() + static_cast<std::ptrdiff_t>(a0), f.drho.begin() + static_cast<std::ptrdiff_t>(a1),
                  0.0);
    });
    auto& w = world_.wall;
    std::fill(w.fx.begin(), w.fx.end(), 0.0);
    std::fill(w.fy.begin(), w.fy.end(), 0.0);
    world_.wall_elastic_energy_J = 0.0;  // summed by the wall effects with their forces
    runPhase(Phase::Density);
    if (world_.pair_terms.any()) {
        // The fluid pair sums of continuity, pressure and viscosity in one loop (engine/step/fluid_pair_pass.hpp),
        // after the density phase has set the per-particle pressure terms; counted as forces.
        const auto t0 = start();
        pair_pass_.run(world_, pool_.get());
        const double s = elapsed(t0);  // one clock read for both sums
        pair_pass_seconds_ += s;
        phase_seconds_[static_cast<std::size_t>(Phase::Forces)] += s;
    }
    runPhase(Phase::Forces);
    // Reactions collected on the massless virtual beads go 1/2-1/2 to their end beads (MODEL §1.3).
    const std::size_t nw = w.size();
    for (std::size_t k = 0; k < nw; ++k) {
        const std::size_t k1 = w.next(k);
        const double hx = 0.5 * world_.virt.fx[k], hy = 0.5 * world_.virt.fy[k];
        w.fx[k] += hx;
        w.fy[k] += hy;
        w.fx[k1] += hx;
        w.fy[k1] += hy;
    }
    runPhase(Phase::Integrate);
    runPhase(Phase::Transport);
    world_.first_step = false;
    world_.step++;
    world_.time_s += world_.dt_s;
    world_.dt_prev_s = world_.dt_s;
    if (follow_limit_ && world_.step % follow_interval_ == 0) world_.dt_s = followedStep();
}

void Simulation::serialize(StateArchive& ar) {
    ar.expect(scene_.name, "scene name");
    ar.expect(static_cast<std::uint64_t>(world_.fluid.size()), "number of fluid particles");
    ar.expect(static_cast<std::uint64_t>(world_.wall.size()), "number of wall beads");
    ar.expect(static_cast<std::uint64_t>(effects_.size()), "number of effects");
    cellsim::serialize(ar, world_);
    if (!ar.saving()) validateLoadedWorld(ar, world_);
    for (std::size_t i = 0; i < effects_.size(); ++i) {
        ar.expect(effect_names_[i], "effect list");
        ar.expect(static_cast<std::uint64_t>(effects_[i]->params().values().size()), "effect parameter count");
        ar.io(effects_[i]->params().values());
        if (!ar.saving()) {
            const ParamSet& ps = effects_[i]->params();
            for (std::size_t k = 0; k < ps.specs().size(); ++k)
                if (!ParamSet::validateNumber(ps.specs()[k], ps.number(static_cast<int>(k))).empty())
                    ar.fail("parameter " + effect_names_[i] + "." + ps.specs()[k].key + " out of its range");
        }
        effects_[i]->serializeState(ar);
        ar.io(effect_stats_[i].calls);
        ar.io(effect_stats_[i].seconds);
    }
    for (double& s : phase_seconds_) ar.io(s);
    if (!ar.saving()) {
        // Re-derive the effects' constants from the loaded parameters, then restore the lists' reference
        // positions (configure asks for a rebuild, which would reorder pairs and break bit-exact continuation).
        configureEffects();
    }
    neighbours_.serialize(ar, world_);
}

std::uint64_t Simulation::stateHash() const {
    StateArchive ar = StateArchive::writer();
    World copy = world_;
    cellsim::serialize(ar, copy);
    return fnv1a64(ar.bytes().data(), ar.bytes().size());
}

Effect* Simulation::effect(const std::string& name) const {
    for (std::size_t i = 0; i < effects_.size(); ++i)
        if (effect_names_[i] == name) return effects_[i].get();
    return nullptr;
}

bool Simulation::hasEffect(const std::string& name) const { return effect(name) != nullptr; }

double Simulation::parameter(const std::string& table, const std::string& key) const {
    Effect* e = effect(table);
    if (!e) throw InputError("parameter " + table + "." + key + ": effect '" + table + "' is not in this scene");
    const int i = e->params().indexOf(key);
    if (i < 0) throw InputError("parameter " + table + "." + key + ": unknown key '" + key + "'");
    return e->params().number(i);
}

std::string Simulation::setParameter(const std::string& table, const std::string& key, double value) {
    Effect* e = effect(table);
    if (!e) throw InputError("parameter " + table + "." + key + ": effect '" + table + "' is not in this scene");
    ParamSet& ps = e->params();
    const int i = ps.indexOf(key);
    if (i < 0) throw InputError("parameter " + table + "." + key + ": unknown key '" + key + "'");
    const ParamSpec& spec = ps.specs()[static_cast<std::size_t>(i)];
    std::string note;
    if (const std::string err = ParamSet::validateNumber(spec, value); !err.empty()) {
        // Out of the parameter's own range: clamp into it and say so (the app's sliders rely on this).
        const double clamped = std::clamp(value, spec.min, spec.max);
        std::ostringstream o;
        o << table << "." << key << " = " << value << " is outside [" << spec.min << ", " << spec.max << "] "
          << spec.unit << "; clamped to " << clamped;
        note = o.str();
        value = std::isfinite(clamped) ? clamped : ps.number(i);
    }
    const double old = ps.number(i);
    ps.setNumber(i, value);
    e->configure(world_);
    if (follow_limit_) world_.dt_s = followedStep();
    if (!options_.allow_unstable_dt && world_.dt_s > stepBudget().limit_s) {
        // The step cannot integrate this value: bisect between the old (stable) and the new value for the
        // largest stable one (the limits are monotone in a stiffness), then report it (DESIGN lesson 6).
        double good = old, bad = value;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (good + bad);
            ps.setNumber(i, mid);
            e->configure(world_);
            (world_.dt_s <= stepBudget().limit_s ? good : bad) = mid;
        }
        ps.setNumber(i, good);
        e->configure(world_);
        std::ostringstream o;
        o.precision(4);
        o << table << "." << key << " = " << value << " " << spec.unit << " needs dt below " << world_.dt_s
          << " s; clamped to " << good << " " << spec.unit << " (" << stepBudget().binding << ")";
        note = o.str();
    }
    return note;
}

Snapshot Simulation::snapshot() const {
    Snapshot s;
    const auto& w = world_.wall;
    const auto& f = world_.fluid;
    s.step = world_.step;
    s.time_s = world_.time_s;
    s.scene_name = scene_.name;
    s.wall_x_m = w.x;
    s.wall_ring_start = w.ring_start;
    s.wall_y_m = w.y;
    s.wall_tension_N = w.tension_N;
    s.wall_thickness_m = world_.wall_thickness_m;
    s.fluid_x_m = f.x;
    s.fluid_y_m = f.y;
    s.fluid_vx_m_s = f.vx;
    s.fluid_vy_m_s = f.vy;
    s.fluid_pressure_Pa = f.pressure;
    s.fluid_density_kg_m3 = f.rho;
    s.fluid_mass_kg = f.mass;
    s.smoothing_length_m = world_.smoothing_length_m;
    if (const PlateReadings& pl = world_.plates; pl.engaged) {
        s.plates_engaged = true;
        s.plate_axis_x = pl.axis_x;
        s.plate_axis_y = pl.axis_y;
        s.plate_centre_x_m = pl.centre_x_m;
        s.plate_centre_y_m = pl.centre_y_m;
        s.plate_separation_m = pl.separation_m;
        s.plate_gap_m = pl.gap_m;
        s.plate_strain = pl.strain();
        s.plate_force_N = pl.force_N();
    }
    if (const ProbeReadings& pr = world_.probe; pr.engaged) {
        s.probe_engaged = true;
        s.probe_x_m = pr.x_m;
        s.probe_y_m = pr.y_m;
        s.probe_radius_m = pr.radius_m;
        s.probe_force_N = pr.force_N();
    }
    if (f.size() > 0) {
        double volume_m3 = 0;
        for (std::size_t a = 0; a < f.size(); ++a) volume_m3 += f.mass[a] / f.rho[a];
        s.particle_spacing_m = std::sqrt(volume_m3 / static_cast<double>(f.size()) / world_.height_m);
    }
    const Measurements m = measure();
    s.turgor_Pa = m.turgor_Pa;
    s.osmotic_potential_Pa = world_.osmotic_potential_Pa;
    s.external_potential_Pa = world_.external_potential_Pa;
    s.permeability_m_Pa_s = world_.permeability_m_Pa_s;
    s.fluid_mass_total_kg = m.mass_kg;
    s.area_m2 = m.area_m2;
    s.dt_s = world_.dt_s;
    s.dt_limit_s = stepBudget().limit_s;
    return s;
}

}  // namespace cellsim
