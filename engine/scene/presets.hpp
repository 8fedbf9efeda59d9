#pragma once
// Accuracy presets: three points picked from the accuracy-versus-cost Pareto front that `cellsim bench
// accuracy` measures (docs/accuracy.md). Each is a resolution, a time-step fraction, a kernel and a density
// method, with the errors and the cost it was measured to have, so a user can pick speed or accuracy by name.
#include <string>
#include <vector>

#include "engine/scene/scene.hpp"

namespace cellsim {

// What the preset was measured to deliver (docs/accuracy.md; the comment at each preset names the run).
struct PresetAccuracy {
    double turgor_pct = 0;          // |P_T / (-Pi) - 1| at the fresh steady state, Pi = -300 kPa
    double young_laplace_pct = 0;   // |P_YL / P_T - 1| at the fresh steady state (MODEL §7.1)
    double hoop_strain_pct = 0;     // |strain / 1.2075 % - 1| (neo-Hookean, docs/validation.md)
    double dried_moisture_pct = 0;  // |X/X0 / (Pi_fresh / (Psi_e - P_T)) - 1| at Psi_e = -0.75 MPa
    double dried_area_pct = 0;      // |A/A0 / (A/A0 of the finest run) - 1| at the same dried state
};

struct PresetCost {
    double wall_s_per_sim_us = 0;   // fresh cell, wall seconds per simulated microsecond (one core)
    double wall_s_to_steady = 0;    // fresh cell, wall seconds to the MODEL §6.3 steady state
};

struct Preset {
    std::string name, summary;
    int fluid_particles = 500;           // N_f; the wall beads and contact follow it (resolutionOverrides)
    std::vector<std::string> overrides;  // "table.key=value" beyond the resolution (dt, kernel, ...)
    std::string density_effect;          // continuity_density or shepard_density ("" keeps the scene's)
    PresetAccuracy expected;
    PresetCost cost;
};

const std::vector<Preset>& presets();                  // classroom, balanced, publication
const Preset* findPreset(const std::string& name);     // nullptr when unknown
const Preset& requirePreset(const std::string& name);  // throws InputError listing the valid names
std::string presetNames();                             // "classroom, balanced, publication"

// The overrides that set N_f = fluid_particles in `scene` and scale what depends on the fluid spacing, from
// the scene's own values (so attractive and repulsive-only contact scenes both keep their form), with the
// spacing ratio s = Delta_new / Delta_scene = sqrt(N_f,scene / N_f):
//   geometry.wall_beads                 N_w / s   (= 100 sqrt(N_f/500) from the seed cell: the virtual-bead
//                                                  spacing stays 2.4x below the fluid spacing, MODEL §1.3)
//   wall_fluid_contact.zero_force_distance_m, cutoff_m     x s   (r0 stays ~half the fluid spacing)
//   wall_fluid_contact.strength_N                          x s   (same load per unit wall length)
//   wall_bending.stiffness_N_m_rad     x 1/s     (k_b = B / l0: the same wall bending rigidity B)
// as assets/scenes/hard/fine.toml does. Throws InputError for a scene without fluid.
std::vector<std::string> resolutionOverrides(const Scene& scene, int fluid_particles);

// "wall_mass_scaling.factor=1" when the scene has wall mass scaling, else nothing: the accuracy study and the
// presets measure with the physical wall inertia (the scaling is a steady-state accelerator).
std::vector<std::string> physicalWallMassOverrides(const Scene& scene);

// Replace the scene's density effect (continuity_density or shepard_density) by `name`, with its default
// table. Throws InputError for another name or a scene that has neither.
void useDensityEffect(Scene& scene, const std::string& name);

// The complete list of "table.key=value" a preset applies to this scene (resolution first, then the physical
// wall mass, then the preset's own).
std::vector<std::string> presetOverrides(const Scene& scene, const Preset& preset);

// The largest of the preset's expected errors [%] (the y axis of docs/img/pareto.png).
double worstErrorPct(const Preset& preset);
// One line for a user: "expected error <= 1.59 % (turgor ..., ...); cost ... s per simulated us, ... s to the
// fresh steady state (measured, docs/accuracy.md)".
std::string presetExpectation(const Preset& preset);

// Apply: the density effect, then applyOverride for each of presetOverrides(); records the name in
// scene.preset. Throws InputError.
void applyPreset(Scene& scene, const Preset& preset);
void applyPreset(Scene& scene, const std::string& name);

}  // namespace cellsim
