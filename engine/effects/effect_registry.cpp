#include <algorithm>

#include "engine/effects/effects.hpp"

namespace cellsim {

const char* phaseName(Phase p) {
    switch (p) {
    case Phase::Predict: return "predict";
    case Phase::Neighbours: return "neighbours";
    case Phase::Density: return "density";
    case Phase::Forces: return "forces";
    case Phase::Integrate: return "integrate";
    case Phase::Transport: return "transport";
    case Phase::Count: break;
    }
    return "?";
}

// The one table. Order = execution order within a phase: the leapfrog moves particles before XSPH corrects
// the drift; all force effects only add to the force accumulators, so their order does not matter.
const std::vector<EffectInfo>& effectRegistry() {
    static const std::vector<EffectInfo> table = {
        effects::continuityDensityInfo(), effects::pressureInfo(),       effects::morrisViscosityInfo(),
        effects::wallFluidContactInfo(),  effects::wallSpringInfo(),     effects::wallDashpotInfo(),
        effects::wallBendingInfo(),       effects::wallWallRepulsionInfo(), effects::lamellaBondsInfo(),
        effects::lamellaFailureInfo(),  // after lamella_bonds: its configure restores the broken flags
        effects::settlingDampingInfo(),
        effects::leapfrogInfo(),          effects::xsphInfo(),           effects::osmoticTransportInfo(),
        effects::cellToCellTransportInfo(),  // after osmotic_transport: it reads each cell's Pi from it
        effects::smoothingRescaleInfo(),  effects::wallContractionInfo(),
        effects::shepardDensityInfo(),    effects::wallMassScalingInfo(),
        // Drying mechanisms (docs/drying.md): Transport phase, after the exchange.
        effects::drySolidsInfo(),         effects::turgorLawInfo(),      effects::wallStiffeningInfo(),
        // Mechanical loading (docs/compression.md): a force effect.
        effects::rigidPlatesInfo(),       effects::probeInfo(),
    };
    return table;
}

const EffectInfo* findEffect(const std::string& name) {
    for (const auto& e : effectRegistry())
        if (e.name == name) return &e;
    return nullptr;
}

std::string missingEffectDependency(const std::vector<std::string>& listed) {
    auto has = [&](const char* name) { return std::find(listed.begin(), listed.end(), name) != listed.end(); };
    if (!listed.empty() && !has("leapfrog"))
        return "no 'leapfrog' listed: it is the integrator that moves particles and beads (MODEL §5.1); every "
               "scene with effects lists it";
    if (has("pressure") && !has("continuity_density") && !has("shepard_density"))
        return "'pressure' needs a density effect (without one the density stays rho0 and the pressure 0, MODEL "
               "§2.6): list 'continuity_density' or 'shepard_density'";
    if (has("cell_to_cell_transport") && (!has("osmotic_transport") || !has("lamella_bonds")))
        return "'cell_to_cell_transport' needs 'osmotic_transport' (each cell's osmotic potential) and "
               "'lamella_bonds' (the length two cells share, TISSUE §T3): list both";
    if (has("lamella_failure") && !has("lamella_bonds"))
        return "'lamella_failure' needs 'lamella_bonds' (the bonds that break, TISSUE §T2): list it";
    return {};
}

std::string effectNames() {
    std::string s;
    for (const auto& e : effectRegistry()) {
        if (!s.empty()) s += ", ";
        s += e.name;
    }
    return s;
}

}  // namespace cellsim
