#pragma once
// The accuracy-versus-cost study (docs/accuracy.md). Each point is one setting (fluid resolution, time-step
// fraction, kernel, density method, or a preset as applyPreset applies it) run on
//   * the fresh cell to its MODEL §6.3 steady state: turgor against -Pi, Young-Laplace pressure against turgor
//     (MODEL §7.1), hoop strain against the neo-Hookean 1.2075 % (docs/validation.md), and the cost;
//   * a short water-potential drying (the drying scene's fresh stage, then its stage 2 taken straight to the
//     stage-6 level Psi_e = -0.75 MPa): X/X0 against the fixed-solute value Pi_fresh / (Psi_e - P_T)
//     (MODEL §4.2 P2) and the dried area A/A0;
// then compared with the finest run (Richardson estimate at the finest resolution itself), fitted for
// convergence order and cost law, and reduced to its Pareto front of wall time against worst error.
#include <limits>
#include <string>
#include <vector>

#include "engine/scene/presets.hpp"
#include "engine/scene/scene.hpp"
#include "engine/study/pareto_chart.hpp"
#include "engine/study/sweep.hpp"

namespace cellsim {

// One point of the study.
struct AccuracySetting {
    std::string group;               // resolution, time_step, kernel, density, preset
    int fluid_particles = 500;       // requested N_f (the lattice seeds at least this many)
    double dt_fraction = 0.75;       // dt = fraction x stability limit (the seed's 5e-9 s is 0.76 at N_f = 500)
    std::string kernel = "quartic";
    std::string density = "continuity_density";
    int shepard_interval = 1;
    std::string shepard_form = "filter";
    const Preset* preset = nullptr;  // group "preset": the preset as applyPreset applies it, nothing else

    std::string label() const;
    // The overrides besides the resolution and the wall mass: what a preset lists.
    std::vector<std::string> overrides() const;
    void apply(Scene& scene) const;  // throws InputError
};

// The points: --quick is N_f = 125 and 250 only; the full study adds the finer resolutions, three time-step
// fractions, two kernels, three Shepard settings and the presets.
std::vector<AccuracySetting> accuracyStudyPoints(bool quick);

// The two scenes every point runs on.
struct AccuracyScenes {
    Scene fresh_cell;  // assets/scenes/fresh_cell.toml
    Scene dried;       // driedScene() of water_potential_drying.toml
};

// The dried-state scene from the water-potential drying scene: its fresh stage, then its stage 2 (van 't Hoff
// solute, h following the mass) with Psi_e = -0.75 MPa (its stage 6, X/X0 ~ 0.4), reached in stage 2's ramp.
// Throws std::runtime_error when the scene lacks that stage or key.
Scene driedScene(Scene water_potential_drying);

// Applies every point to both scenes, so that a bad setting fails before anything runs. Throws InputError.
void checkAccuracyPoints(const std::vector<AccuracySetting>& points, const AccuracyScenes& scenes);

struct AccuracyResult {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    AccuracySetting s;
    std::string status = "ok";
    // What ran, read back from the scene (a preset's row shows its own settings).
    double dt_fraction = kNaN;
    std::string kernel, density, shepard_interval, shepard_form;
    std::size_t n_f = 0, n_w = 0;
    double spacing_m = kNaN, dt_s = kNaN, limit_s = kNaN;
    // Fresh cell at its steady state.
    bool fresh_steady = false;
    double fresh_sim_s = kNaN, fresh_wall_s = kNaN, fresh_steps = kNaN;
    double turgor_Pa = kNaN, young_laplace_Pa = kNaN, hoop_strain = kNaN, area_m2 = kNaN;
    // Dried state.
    bool dried_steady = false;
    double dried_wall_s = kNaN, X = kNaN, X_ref = kNaN, A_over_A0 = kNaN, dried_turgor_Pa = kNaN;
    // Errors [%] (signed) and costs.
    double e_turgor = kNaN, e_yl = kNaN, e_hoop = kNaN, e_X = kNaN;
    double e_area_fine = kNaN, e_turgor_fine = kNaN, e_dried_area_fine = kNaN;
    double e_dried_area_est = kNaN;  // at the finest N_f: Richardson estimate of the dried-area error (unsigned)
    double worst = kNaN;             // max |error| over all the above
    double s_per_us = kNaN, s_to_steady = kNaN, particle_steps_per_s = kNaN, total_wall_s = kNaN;
    bool pareto = false;
    bool reference = false;  // the finest resolution run: the reference of the "vs finest" errors
    bool at_finest = false;  // at the reference's resolution: no "vs finest" errors
    // Measured (not unstable). A state that only missed the strict MODEL §6.3 test within its time limit is
    // still a measurement: at N_f = 4000 the dried wall creeps with area flat to 1e-4 for the last 800 us.
    bool usable() const { return status.find("unstable") == std::string::npos; }
    std::string label() const;
};

// Runs one point on the fresh cell and, with `dried`, on the dried scene, sequentially on this thread (the wall
// times are a one-core cost). The errors against the references are filled in; those against the finest run
// are compareWithFinest's.
AccuracyResult runAccuracyPoint(const AccuracySetting& s, const AccuracyScenes& scenes, bool dried);

struct AccuracyFits {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    LineFit yl, hoop, area, dried_area, worst;  // |error| ~ Delta^p over the resolution runs
    LineFit cost, cost_big;                     // wall s per simulated us ~ N_f^a (all runs; N_f >= 500)
    double richardson_pct = kNaN;               // estimated dried A/A0 error of the finest resolution itself
};

// Richardson estimate of the error of a fine result with order-p convergence in the spacing, from a coarse one:
// |fine - coarse| / ((coarse_spacing / fine_spacing)^p - 1), as a percentage of fine (a positive quantity).
double richardsonErrorPct(double fine, double coarse, double fine_spacing_m, double coarse_spacing_m, double order);

// The finest usable run of the resolution group is the reference of the "vs finest" errors. Runs at its own
// resolution get none (they share its discretisation error); their dried-area error is instead the Richardson
// estimate from the two finest resolutions with the fitted order p (from three resolution runs on, p > 0).
// Then the worst error of each run, the fits, and the Pareto front: the usable runs no other run beats on both
// wall time and worst error (two rows of one configuration do not compete).
AccuracyFits compareWithFinest(std::vector<AccuracyResult>& results);

// accuracy.csv: one row a run; an empty cell is "not measured". `dried`: the dried state was run.
const std::vector<std::string>& accuracyCsvColumns();
std::string accuracyCsv(const std::vector<AccuracyResult>& results, bool dried);

// The chart of accuracy.csv: worst error against total wall time, one colour a group, the front marked.
ParetoChart accuracyParetoChart(const std::vector<AccuracyResult>& results, bool dried);

// The printed summary: one line a run, then the convergence and cost fits.
std::string accuracyTable(const std::vector<AccuracyResult>& results, const AccuracyFits& fits);

// True when a run went unstable (a run that is only slow to settle is reported, not failed).
bool anyUnstable(const std::vector<AccuracyResult>& results);

}  // namespace cellsim
