#include "engine/scene/presets.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/effects/effect.hpp"
#include "engine/core/input_error.hpp"

namespace cellsim {

namespace {

std::string assignment(const std::string& table_key, double value) {
    std::ostringstream o;
    o.precision(10);
    o << table_key << "=" << value;
    return o.str();
}

const char* const kDensityEffects[] = {"continuity_density", "shepard_density"};

}  // namespace

// Picked from the Pareto front of `cellsim bench accuracy --out out/accuracy` (docs/accuracy.md). Each
// preset's numbers are its own row of that study ("preset" group), measured exactly as applyPreset applies
// it. Errors in % (absolute values); costs on one core (timings repeat to about +-15 %). The Young-Laplace and hoop-strain
// errors scatter by about +-1.5 % from one resolution to the next at N_f <= 500 (the edge settling of MODEL
// §0.4 P2): the classroom preset's 0.15 % is its measured value, not a bound (N_f = 125 reads 1.4 %).
const std::vector<Preset>& presets() {
    static const std::vector<Preset> table = {
        {"classroom", "N_f 250, dt 0.9 of the limit: fast (a drying stage in seconds), errors up to ~2 %", 250,
         {"numerics.dt_mode=follow_limit", "numerics.dt_safety=0.9", "numerics.dt_s=1e-5", "numerics.kernel=quartic"},
         "continuity_density",
         // turgor, Young-Laplace, hoop strain, dried X/X0, dried A/A0 vs the finest run [%]
         {0.0002, 0.15, 0.07, 0.0002, 1.77},
         // wall s per simulated us, wall s to the fresh steady state
         {0.0020, 0.20}},
        {"balanced", "N_f 1000, dt 0.75 of the limit: about half a percent", 1000,
         {"numerics.dt_mode=follow_limit", "numerics.dt_safety=0.75", "numerics.dt_s=1e-5", "numerics.kernel=quartic"},
         "continuity_density", {0.0003, 0.50, 0.49, 0.0002, 0.45}, {0.016, 2.4}},
        {"publication", "N_f 4000, dt 0.9 of the limit: the finest resolution measured, below 0.1 %", 4000,
         {"numerics.dt_mode=follow_limit", "numerics.dt_safety=0.9", "numerics.dt_s=1e-5", "numerics.kernel=quartic"},
         "continuity_density",
         // dried A/A0: no finer run to compare with; the Richardson estimate of its resolution error
         {0.0003, 0.006, 0.016, 0.0011, 0.005}, {0.11, 11.0}},
    };
    return table;
}

const Preset* findPreset(const std::string& name) {
    for (const Preset& p : presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::string presetNames() {
    std::string s;
    for (const Preset& p : presets()) s += (s.empty() ? "" : ", ") + p.name;
    return s;
}

const Preset& requirePreset(const std::string& name) {
    if (const Preset* p = findPreset(name)) return *p;
    throw InputError("unknown preset '" + name + "'; valid presets: " + presetNames());
}

std::vector<std::string> resolutionOverrides(const Scene& scene, int fluid_particles) {
    const ParamSet& g = scene.table("geometry");
    const int n_scene = g.integer("fluid_particles");
    if (n_scene <= 0 || fluid_particles <= 0)
        throw InputError("resolution: the scene '" + scene.name + "' has no fluid particles to scale from");
    const double s = std::sqrt(static_cast<double>(n_scene) / fluid_particles);  // Delta_new / Delta_scene
    std::vector<std::string> out = {
        assignment("geometry.fluid_particles", fluid_particles),
        assignment("geometry.wall_beads", std::max(3.0, std::round(g.integer("wall_beads") / s))),
    };
    if (scene.hasEffect("wall_fluid_contact")) {
        const ParamSet& c = scene.table("wall_fluid_contact");
        for (const char* key : {"zero_force_distance_m", "cutoff_m", "strength_N"})
            out.push_back(assignment(std::string("wall_fluid_contact.") + key, c.real(key) * s));
    }
    if (scene.hasEffect("wall_bending")) {
        const double kb = scene.table("wall_bending").real("stiffness_N_m_rad");
        out.push_back(assignment("wall_bending.stiffness_N_m_rad", kb / s));
    }
    return out;
}

std::vector<std::string> physicalWallMassOverrides(const Scene& scene) {
    // The study's errors (and so the presets') are those of the physical wall inertia: wall mass scaling is a
    // steady-state accelerator and shifts the edge settling, hence the Young-Laplace reading, within its
    // +-2 % scatter (MODEL §0.4 P2; N_f = 250: +0.15 % at factor 1, +2.2 % at 2, +3.6 % at 4).
    if (scene.hasEffect("wall_mass_scaling")) return {"wall_mass_scaling.factor=1"};
    return {};
}

void useDensityEffect(Scene& scene, const std::string& name) {
    bool known = false;
    for (const char* d : kDensityEffects) known = known || name == d;
    if (!known) throw InputError("density method '" + name + "': expected continuity_density or shepard_density");
    for (std::string& e : scene.effects) {
        if (e != kDensityEffects[0] && e != kDensityEffects[1]) continue;
        if (e == name) return;
        scene.tables.erase(e);
        e = name;
        const EffectInfo* info = findEffect(name);
        scene.tables[name] = ParamSet(name, &info->params);
        return;
    }
    throw InputError("density method '" + name + "': the scene '" + scene.name + "' has no density effect to replace");
}

std::vector<std::string> presetOverrides(const Scene& scene, const Preset& preset) {
    std::vector<std::string> out = resolutionOverrides(scene, preset.fluid_particles);
    const std::vector<std::string> wall_mass = physicalWallMassOverrides(scene);
    out.insert(out.end(), wall_mass.begin(), wall_mass.end());
    out.insert(out.end(), preset.overrides.begin(), preset.overrides.end());
    return out;
}

void applyPreset(Scene& scene, const Preset& preset) {
    const std::vector<std::string> overrides = presetOverrides(scene, preset);  // from the scene as it was
    if (!preset.density_effect.empty()) useDensityEffect(scene, preset.density_effect);
    for (const std::string& o : overrides) applyOverride(scene, o);
    scene.preset = preset.name;
}

double worstErrorPct(const Preset& p) {
    const PresetAccuracy& e = p.expected;
    return std::max({e.turgor_pct, e.young_laplace_pct, e.hoop_strain_pct, e.dried_moisture_pct, e.dried_area_pct});
}

std::string presetExpectation(const Preset& p) {
    const PresetAccuracy& e = p.expected;
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(2);
    o << "expected error <= " << worstErrorPct(p) << " % (turgor " << e.turgor_pct << " %, Young-Laplace "
      << e.young_laplace_pct << " %, hoop strain " << e.hoop_strain_pct << " %, dried X/X0 " << e.dried_moisture_pct
      << " %, dried A/A0 " << e.dried_area_pct << " %); cost ";
    o.precision(3);
    o << p.cost.wall_s_per_sim_us << " s per simulated us, ";
    o.precision(2);
    o << p.cost.wall_s_to_steady << " s to the fresh steady state on one core (measured, docs/accuracy.md)";
    return o.str();
}

void applyPreset(Scene& scene, const std::string& name) { applyPreset(scene, requirePreset(name)); }

}  // namespace cellsim
