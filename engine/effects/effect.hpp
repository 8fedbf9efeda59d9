#pragma once
// An effect is one physical mechanism (a force, a density update, the integrator, water transport).
// Each declares the step phases it joins (LAMMPS-style setmask); the stepper builds the per-phase lists once
// from the scene, so an effect the scene does not list is never constructed, never called, allocates nothing.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/param.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

// Phases of one step, in order (MODEL Appendix B). Neighbours is run by the stepper itself.
enum class Phase : int { Predict = 0, Neighbours, Density, Forces, Integrate, Transport, Count };
constexpr int kPhaseCount = static_cast<int>(Phase::Count);
const char* phaseName(Phase p);
constexpr unsigned phaseBit(Phase p) { return 1u << static_cast<unsigned>(p); }

struct StepLimit {
    double dt_s = std::numeric_limits<double>::infinity();  // largest stable step this effect allows [s]
    std::string what;                                        // e.g. "wall spring chain 2/omega_max"
};

class Effect {
public:
    explicit Effect(ParamSet params) : params_(std::move(params)) {}
    virtual ~Effect() = default;
    Effect(const Effect&) = delete;
    Effect& operator=(const Effect&) = delete;

    // (Re)derive cached constants from the parameters and the world; declare neighbour needs.
    // Called once before the first step and again after every parameter change.
    virtual void configure(World& world) = 0;
    virtual void run(Phase phase, World& world) = 0;
    // The stability limit this effect imposes on dt (MODEL §5.3); infinite when it imposes none.
    virtual StepLimit stepLimit(const World&) const { return {}; }
    // State the effect keeps besides its parameters (saved and restored with the simulation state).
    virtual void serializeState(StateArchive&) {}

    const ParamSet& params() const { return params_; }
    ParamSet& params() { return params_; }

protected:
    ParamSet params_;
};

struct EffectInfo {
    std::string name;        // the scene's name for it, e.g. "wall_spring"
    std::string summary;     // one line, with the MODEL section
    unsigned phases = 0;     // phaseBit() mask
    std::vector<ParamSpec> params;
    std::function<std::unique_ptr<Effect>(ParamSet)> make;
};

// The one table of all effects, in execution order within each phase.
const std::vector<EffectInfo>& effectRegistry();
const EffectInfo* findEffect(const std::string& name);
std::string effectNames();  // "a, b, c" for error messages
// Why a list of effects cannot run (an effect listed without one it depends on), naming the missing one; "" if
// it can.
std::string missingEffectDependency(const std::vector<std::string>& listed);

}  // namespace cellsim
