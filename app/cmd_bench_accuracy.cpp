// cellsim bench accuracy: the accuracy-versus-cost study (docs/accuracy.md). Each point of the study is one
// setting (fluid resolution, time-step fraction, kernel, density method) run on
//   * the fresh cell (assets/scenes/fresh_cell.toml) to its MODEL §6.3 steady state: turgor against -Pi,
//     Young-Laplace pressure against turgor (MODEL §7.1), hoop strain against the neo-Hookean 1.2075 %
//     (docs/validation.md), and the cost (wall seconds per simulated us, to steady state, particle-steps/s);
//   * a short water-potential drying (water_potential_drying.toml: its fresh stage, then its stage 2 switches
//     taken straight to the stage-6 level Psi_e = -0.75 MPa in one 100 us ramp): X/X0 against the fixed-solute
//     value Pi_fresh / (Psi_e - P_T) (MODEL §4.2 P2) and the dried area A/A0.
// and compared with the finest run (steady area, turgor, dried A/A0; for the runs at the finest N_f itself a
// Richardson estimate of the dried-area error instead). Writes DIR/accuracy.csv (one row a run),
// DIR/pareto.gp and DIR/pareto.png (worst error against wall time, log-log, Pareto front marked), and prints
// a table with the fitted convergence order and cost law. --quick: N_f = 125 and 250, fresh cell only (CI).
// `accuracy` is a subcommand of `bench` (cmd_bench.cpp owns `bench` and calls addBenchAccuracyCommand).
// Runs are sequential on one thread so that the wall times are a one-core cost.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/child_process.hpp"
#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/scene/presets.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/study/sweep.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Analytic references.
constexpr double kTurgorRef_Pa = 300e3;     // -Pi of the fresh cell (seed Table 1)
constexpr double kHoopStrainRef = 0.012075; // neo-Hookean ring at 300 kPa: (1 - P R0/(G t_w))^(-1/4) - 1
constexpr double kDriedPsi_Pa = -0.75e6;    // external water potential of the dried state (drying stage 6)

// One point of the study.
struct Setting {
    std::string group;               // resolution, time_step, kernel, density, preset
    int fluid_particles = 500;       // requested N_f (the lattice seeds at least this many)
    double dt_fraction = 0.75;       // dt = fraction x stability limit (the seed's 5e-9 s is 0.76 at N_f = 500)
    std::string kernel = "quartic";
    std::string density = "continuity_density";
    int shepard_interval = 1;
    std::string shepard_form = "filter";
    const Preset* preset = nullptr;  // group "preset": the preset as applyPreset applies it, nothing else

    std::string label() const {
        std::ostringstream o;
        if (preset) o << preset->name;
        else if (group == "resolution") o << "N" << fluid_particles;
        else if (group == "time_step") o << "dt" << dt_fraction;
        else if (group == "kernel") o << kernel;
        else o << "shepard k" << shepard_interval << (shepard_form == "filter" ? "" : " sum");
        return o.str();
    }
    // The overrides besides the resolution: what a preset lists.
    std::vector<std::string> overrides() const {
        std::ostringstream f;
        f << "numerics.dt_safety=" << dt_fraction;
        std::vector<std::string> o = {"numerics.dt_mode=follow_limit", f.str(),
                                      "numerics.dt_s=1e-5",  // no cap: dt follows the limit
                                      "numerics.kernel=" + kernel};
        if (density == "shepard_density") {
            o.push_back("shepard_density.interval_steps=" + std::to_string(shepard_interval));
            o.push_back("shepard_density.form=" + shepard_form);
        }
        return o;
    }
    void apply(Scene& scene) const {
        if (preset) return applyPreset(scene, *preset);
        for (const std::string& o : resolutionOverrides(scene, fluid_particles)) applyOverride(scene, o);
        useDensityEffect(scene, density);
        for (const std::string& o : overrides()) applyOverride(scene, o);
    }
};

std::vector<Setting> studyPoints(bool quick) {
    std::vector<Setting> pts;
    auto add = [&](Setting s) { pts.push_back(std::move(s)); };
    if (quick) {
        for (int n : {125, 250}) add({"resolution", n});
        return pts;
    }
    for (int n : {125, 250, 500, 1000, 2000, 4000}) add({"resolution", n});
    for (double f : {0.25, 0.5, 0.9}) add({"time_step", 500, f});
    for (const char* k : {"cubic_spline", "wendland_c2"}) add({"kernel", 500, 0.75, k});
    add({"density", 500, 0.75, "quartic", "shepard_density", 1, "filter"});
    add({"density", 500, 0.75, "quartic", "shepard_density", 20, "filter"});
    add({"density", 500, 0.75, "quartic", "shepard_density", 1, "summation"});  // MODEL §4.4.2's failing form
    // The presets exactly as applyPreset applies them: their measured numbers come from these rows.
    for (const Preset& p : presets()) {
        Setting s{"preset", p.fluid_particles};
        s.preset = &p;
        add(s);
    }
    return pts;
}

struct RunOutcome {
    bool healthy = true;
    std::string message;
    std::vector<StageRecord> records;
    std::size_t n_f = 0, n_w = 0;
    double spacing_m = 0, dt_s = 0, limit_s = 0, wall_s = 0;
    // What ran, read back from the scene (a preset's row shows its own settings).
    double dt_fraction = 0;
    std::string kernel, density, shepard_interval, shepard_form;
};

RunOutcome runScene(Scene scene, const Setting& s) {
    s.apply(scene);
    RunOutcome r;
    const ParamSet& num = scene.table("numerics");
    r.dt_fraction = num.real("dt_safety");
    r.kernel = num.choice("kernel");
    r.density = scene.hasEffect("shepard_density") ? "shepard_density" : "continuity_density";
    if (scene.hasEffect("shepard_density")) {
        r.shepard_interval = std::to_string(scene.table("shepard_density").integer("interval_steps"));
        r.shepard_form = scene.table("shepard_density").choice("form");
    }
    const auto t0 = Clock::now();
    Runner runner(std::move(scene));
    runner.keepLastGoodState(false);  // no state copy every sample: it would be part of the measured cost
    const World& w = runner.sim().world();
    r.n_f = w.fluid.size();
    r.n_w = w.wall.size();
    r.spacing_m = w.fluid_spacing_m;
    r.dt_s = w.dt_s;
    r.limit_s = runner.sim().stepBudget().limit_s;
    while (runner.advance(RunTarget{-1, true})) {
    }
    r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.records = runner.protocol().records();
    r.healthy = runner.healthy();
    if (!r.healthy) r.message = runner.failure().message;
    return r;
}

// The dried-state scene: water_potential_drying's fresh stage, then its stage 2 (van 't Hoff solute, h
// following the mass) with the Psi_e of its stage 6 (-0.75 MPa, X/X0 ~ 0.4), reached in stage 2's ramp.
Scene driedScene() {
    Scene s = loadScene(resolveScene("water_potential_drying"));
    if (s.stages.size() < 2) throw std::runtime_error(s.path + ": expected a fresh stage and a drying stage");
    Stage dried = s.stages[1];
    bool found = false;
    for (ParamChange& c : dried.changes)
        if (c.table == "osmotic_transport" && c.key == "external_potential_Pa") {
            c.value = kDriedPsi_Pa;
            found = true;
        }
    if (!found) throw std::runtime_error(s.path + ": stage 2 does not set osmotic_transport.external_potential_Pa");
    dried.label = "Psi_e = -0.75 MPa";
    s.stages = {s.stages[0], dried};
    return s;
}

struct Result {
    Setting s;
    std::string status = "ok";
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
    std::string label() const { return s.label() + (reference ? " (reference)" : at_finest ? " (finest N_f)" : ""); }
};

double pct(double value, double ref) { return 100.0 * (value / ref - 1.0); }

Result runPoint(const Setting& s, bool dried) {
    Result r;
    r.s = s;
    const RunOutcome f = runScene(loadScene(resolveScene("fresh_cell")), s);
    r.n_f = f.n_f;
    r.n_w = f.n_w;
    r.spacing_m = f.spacing_m;
    r.dt_s = f.dt_s;
    r.limit_s = f.limit_s;
    r.total_wall_s = f.wall_s;
    r.dt_fraction = f.dt_fraction;
    r.kernel = f.kernel;
    r.density = f.density;
    r.shepard_interval = f.shepard_interval;
    r.shepard_form = f.shepard_form;
    if (!f.healthy || f.records.empty()) {
        r.status = "fresh unstable: " + f.message;
        return r;
    }
    const StageRecord& fr = f.records.front();
    r.fresh_steady = fr.steady;
    r.fresh_sim_s = fr.end_s - fr.start_s;
    r.fresh_wall_s = fr.wall_s;
    r.fresh_steps = static_cast<double>(fr.end.step);
    r.turgor_Pa = fr.end.turgor_Pa;
    r.young_laplace_Pa = fr.end.young_laplace_Pa;
    r.hoop_strain = fr.end.hoop_strain;
    r.area_m2 = fr.end.area_m2;
    r.e_turgor = pct(r.turgor_Pa, kTurgorRef_Pa);
    r.e_yl = pct(r.young_laplace_Pa, r.turgor_Pa);
    r.e_hoop = pct(r.hoop_strain, kHoopStrainRef);
    r.s_per_us = r.fresh_wall_s / (r.fresh_sim_s * 1e6);
    if (r.fresh_steady) r.s_to_steady = r.fresh_wall_s;
    r.particle_steps_per_s = static_cast<double>(r.n_f) * r.fresh_steps / r.fresh_wall_s;
    if (!r.fresh_steady) r.status = "fresh not steady in 1 ms";
    if (!dried) return r;
    const RunOutcome d = runScene(driedScene(), s);
    r.total_wall_s += d.wall_s;
    r.dried_wall_s = d.wall_s;
    if (!d.healthy || d.records.size() < 2) {
        r.status = "dried unstable: " + d.message;
        return r;
    }
    const Measurements& m0 = d.records[0].end;  // this scene's own fresh reference
    const Measurements& m1 = d.records[1].end;
    r.dried_steady = d.records[1].steady;
    r.dried_turgor_Pa = m1.turgor_Pa;
    r.X = m1.mass_kg / m0.mass_kg;
    r.X_ref = m0.osmotic_Pa / (m1.external_Pa - m1.turgor_Pa);  // Pi_fresh / (Psi_e - P_T), MODEL §4.2 P2
    r.A_over_A0 = m1.area_m2 / m0.area_m2;
    r.e_X = pct(r.X, r.X_ref);
    if (!r.dried_steady && r.status == "ok") r.status = "dried not steady in 1 ms";
    return r;
}

// Least-squares log-log slope of y against x over the finite positive pairs.
LineFit logFit(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] > 0 && y[i] > 0 && std::isfinite(x[i]) && std::isfinite(y[i])) {
            lx.push_back(std::log(x[i]));
            ly.push_back(std::log(y[i]));
        }
    return fitLine(lx, ly);
}

struct StudyFits {
    LineFit yl, hoop, area, dried_area, worst;  // |error| ~ Delta^p over the resolution runs
    LineFit cost, cost_big;                     // wall s per simulated us ~ N_f^a (all runs; N_f >= 500)
    double richardson_pct = kNaN;               // estimated dried A/A0 error of the finest resolution itself
};

// The finest run of the resolution group is the reference of the "vs finest" errors. Runs at its own
// resolution get none (they share its discretisation error, so a difference from it says nothing); instead
// their dried-area error is estimated by Richardson extrapolation from the two finest resolutions with the
// fitted order p: |A_f - A_c| / ((Delta_c / Delta_f)^p - 1). Then the worst error of each run, the fits, and
// the Pareto front (the runs no other run beats on both wall time and worst error).
StudyFits compare(std::vector<Result>& rs) {
    StudyFits fits;
    std::vector<Result*> res;  // usable resolution runs, coarse to fine
    for (Result& r : rs)
        if (r.s.group == "resolution" && r.usable()) res.push_back(&r);
    std::sort(res.begin(), res.end(), [](const Result* a, const Result* b) { return a->n_f < b->n_f; });
    Result* fine = res.empty() ? nullptr : res.back();
    if (fine) fine->reference = true;
    for (Result& r : rs) {
        r.at_finest = fine && r.n_f == fine->n_f;
        if (fine && !r.at_finest) {
            r.e_area_fine = pct(r.area_m2, fine->area_m2);
            r.e_turgor_fine = pct(r.turgor_Pa, fine->turgor_Pa);
            r.e_dried_area_fine = pct(r.A_over_A0, fine->A_over_A0);
        }
    }
    auto column = [&](auto get) {
        std::vector<double> v;
        for (const Result* r : res) v.push_back(get(*r));
        return v;
    };
    const std::vector<double> dx = column([](const Result& r) { return r.spacing_m; });
    fits.yl = logFit(dx, column([](const Result& r) { return std::abs(r.e_yl); }));
    fits.hoop = logFit(dx, column([](const Result& r) { return std::abs(r.e_hoop); }));
    fits.area = logFit(dx, column([](const Result& r) { return std::abs(r.e_area_fine); }));
    fits.dried_area = logFit(dx, column([](const Result& r) { return std::abs(r.e_dried_area_fine); }));
    if (res.size() >= 2 && fits.dried_area.n >= 3 && fits.dried_area.slope > 0) {
        const Result& c = *res[res.size() - 2];
        const double ratio = std::pow(c.spacing_m / fine->spacing_m, fits.dried_area.slope) - 1.0;
        fits.richardson_pct = 100.0 * std::abs(fine->A_over_A0 - c.A_over_A0) / ratio / fine->A_over_A0;
    }
    for (Result& r : rs) {
        if (r.at_finest && std::isfinite(r.A_over_A0)) r.e_dried_area_est = fits.richardson_pct;
        double worst = kNaN;
        for (double e : {r.e_turgor, r.e_yl, r.e_hoop, r.e_X, r.e_area_fine, r.e_turgor_fine, r.e_dried_area_fine,
                         r.e_dried_area_est})
            if (std::isfinite(e)) worst = std::isfinite(worst) ? std::max(worst, std::abs(e)) : std::abs(e);
        r.worst = worst;
    }
    fits.worst = logFit(dx, column([](const Result& r) { return r.worst; }));
    const std::vector<double> nf = column([](const Result& r) { return static_cast<double>(r.n_f); });
    const std::vector<double> cost = column([](const Result& r) { return r.s_per_us; });
    fits.cost = logFit(nf, cost);
    // Below N_f ~ 500 the per-step costs that do not grow with N_f (wall, sampling, list checks) weigh in.
    std::vector<double> nf_big, cost_big;
    for (std::size_t i = 0; i < nf.size(); ++i)
        if (nf[i] >= 500) {
            nf_big.push_back(nf[i]);
            cost_big.push_back(cost[i]);
        }
    fits.cost_big = logFit(nf_big, cost_big);
    // Two rows of one configuration (a preset that equals a study point) differ only by timing noise: neither
    // is taken to beat the other.
    auto same = [](const Result& a, const Result& b) {
        return a.n_f == b.n_f && a.dt_fraction == b.dt_fraction && a.kernel == b.kernel && a.density == b.density &&
               a.shepard_interval == b.shepard_interval && a.shepard_form == b.shepard_form;
    };
    for (Result& a : rs) {
        if (!a.usable() || !std::isfinite(a.worst)) continue;
        a.pareto = true;
        for (const Result& b : rs) {
            if (&a == &b || !b.usable() || !std::isfinite(b.worst) || same(a, b)) continue;
            const bool no_worse = b.total_wall_s <= a.total_wall_s && b.worst <= a.worst;
            const bool better = b.total_wall_s < a.total_wall_s || b.worst < a.worst;
            if (no_worse && better) a.pareto = false;
        }
    }
    return fits;
}

std::string num(double v) {
    if (!std::isfinite(v)) return "";  // an empty cell is "not measured"
    char b[32];
    std::snprintf(b, sizeof b, "%.8g", v);  // enough digits to recompute the "vs finest" errors
    return b;
}

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> c = {
        "group", "label", "fluid_particles_requested", "fluid_particles", "wall_beads", "spacing_m", "kernel",
        "density", "shepard_interval_steps", "shepard_form", "dt_fraction", "dt_s", "dt_limit_s",
        "fresh_steady", "fresh_sim_s", "fresh_steps", "turgor_Pa", "young_laplace_Pa", "hoop_strain", "area_m2",
        "dried_steady", "dried_X_over_X0", "dried_X_ref", "dried_A_over_A0", "dried_turgor_Pa",
        "err_turgor_pct", "err_young_laplace_pct", "err_hoop_strain_pct", "err_dried_X_pct",
        "err_area_vs_finest_pct", "err_turgor_vs_finest_pct", "err_dried_area_vs_finest_pct",
        "err_dried_area_richardson_pct", "worst_error_pct",
        "wall_s_per_sim_us", "wall_s_to_steady", "particle_steps_per_s", "fresh_wall_s", "dried_wall_s",
        "wall_s_total", "pareto", "status"};
    return c;
}

std::string csv(const std::vector<Result>& rs, bool dried) {
    std::ostringstream o;
    for (std::size_t i = 0; i < csvColumns().size(); ++i) o << (i ? "," : "") << csvColumns()[i];
    o << "\n";
    for (const Result& r : rs) {
        o << r.s.group << ",\"" << r.label() << "\"," << r.s.fluid_particles << "," << r.n_f << "," << r.n_w << ","
          << num(r.spacing_m) << "," << r.kernel << "," << r.density << "," << r.shepard_interval << ","
          << r.shepard_form << "," << num(r.dt_fraction) << "," << num(r.dt_s) << ","
          << num(r.limit_s) << "," << (r.fresh_steady ? 1 : 0) << "," << num(r.fresh_sim_s) << ","
          << num(r.fresh_steps) << "," << num(r.turgor_Pa) << "," << num(r.young_laplace_Pa) << ","
          << num(r.hoop_strain) << "," << num(r.area_m2) << "," << (dried ? (r.dried_steady ? "1" : "0") : "")
          << "," << num(r.X) << "," << num(r.X_ref) << "," << num(r.A_over_A0) << "," << num(r.dried_turgor_Pa)
          << "," << num(r.e_turgor) << "," << num(r.e_yl) << "," << num(r.e_hoop) << "," << num(r.e_X) << ","
          << num(r.e_area_fine) << "," << num(r.e_turgor_fine) << "," << num(r.e_dried_area_fine) << ","
          << num(r.e_dried_area_est) << "," << num(r.worst) << "," << num(r.s_per_us) << ","
          << num(r.s_to_steady) << ","
          << num(r.particle_steps_per_s) << "," << num(r.fresh_wall_s) << "," << num(r.dried_wall_s) << ","
          << num(r.total_wall_s) << "," << (r.pareto ? 1 : 0) << ",\"" << r.status << "\"\n";
    }
    return o.str();
}

// The picture: worst error against wall time, log-log, one colour a group, the Pareto front joined and ringed.
// The plot area is pinned to fixed screen pixels, so each label's box can be computed from its point: a label
// takes the first of eight places round its point that overlaps no marker, no earlier label and not the key.
namespace plot {

constexpr double kWidth = 1400, kHeight = 900;                     // pngcairo size [px]
constexpr double kLeft = 0.08, kRight = 0.98, kBottom = 0.09, kTop = 0.91;  // plot area [screen fraction]
constexpr double kCharW = 7.5, kCharH = 15;                        // a character of the 11-pt label font [px]

struct Box {
    double x0, y0, x1, y1;
    bool hits(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

double decadeBelow(double v) { return std::pow(10.0, std::floor(std::log10(v))); }
double decadeAbove(double v) { return std::pow(10.0, std::ceil(std::log10(v) + 1e-9)); }

struct Axes {
    double x0, x1, y0, y1;  // log-axis ranges
    double px(double x) const {
        return kWidth * (kLeft + (kRight - kLeft) * std::log10(x / x0) / std::log10(x1 / x0));
    }
    double py(double y) const {
        return kHeight * (kBottom + (kTop - kBottom) * std::log10(y / y0) / std::log10(y1 / y0));
    }
};

struct Placed {
    double dx, dy;  // offset of the anchor from the point [px]
    const char* align;
};

// The label places tried, nearest first: right, left, above, below, then the four diagonals.
Placed place(double px, double py, double text_w, double gap, const std::vector<Box>& taken, const Box& area,
             Box& out) {
    const double h = kCharH;
    const Placed tries[] = {{gap, 0, "left"},
                            {-gap, 0, "right"},
                            {0, gap + h / 2, "center"},
                            {0, -gap - h / 2, "center"},
                            {gap * 0.7, gap * 0.9, "left"},
                            {gap * 0.7, -gap * 0.9, "left"},
                            {-gap * 0.7, gap * 0.9, "right"},
                            {-gap * 0.7, -gap * 0.9, "right"}};
    for (const Placed& t : tries) {
        const double ax = px + t.dx, ay = py + t.dy;
        const std::string align = t.align;
        const double x0 = align == "left" ? ax : align == "right" ? ax - text_w : ax - text_w / 2;
        const Box b{x0, ay - h / 2, x0 + text_w, ay + h / 2};
        if (b.x0 < area.x0 || b.x1 > area.x1 || b.y0 < area.y0 || b.y1 > area.y1) continue;
        if (std::none_of(taken.begin(), taken.end(), [&](const Box& o) { return b.hits(o); })) {
            out = b;
            return t;
        }
    }
    const double x0 = px + gap;
    out = {x0, py - h / 2, x0 + text_w, py + h / 2};
    return tries[0];  // nowhere free: to the right, as gnuplot would
}

}  // namespace plot

std::string gnuplotScript(const std::vector<Result>& rs, bool dried) {
    using namespace plot;
    std::vector<const Result*> shown, front;
    for (const Result& r : rs)
        if (std::isfinite(r.worst) && r.worst > 0 && r.total_wall_s > 0) shown.push_back(&r);
    for (const Result* r : shown)
        if (r->pareto) front.push_back(r);
    std::sort(front.begin(), front.end(),
              [](const Result* a, const Result* b) { return a->total_wall_s < b->total_wall_s; });
    Axes ax{1, 10, 1, 10};
    if (!shown.empty()) {
        ax = {1e300, 0, 1e300, 0};
        for (const Result* r : shown) {
            ax.x0 = std::min(ax.x0, r->total_wall_s);
            ax.x1 = std::max(ax.x1, r->total_wall_s);
            ax.y0 = std::min(ax.y0, r->worst);
            ax.y1 = std::max(ax.y1, r->worst);
        }
        ax = {decadeBelow(ax.x0), decadeAbove(ax.x1), decadeBelow(ax.y0), decadeAbove(ax.y1)};
    }
    struct Style {
        const char* group;
        const char* colour;
        int point_type;
    };
    const Style styles[] = {{"resolution", "#1f4e9c", 7}, {"time_step", "#2e8b57", 7}, {"kernel", "#d2691e", 7},
                            {"density", "#8e44ad", 7},    {"preset", "#000000", 5}};
    auto colourOf = [&](const Result& r) {
        for (const Style& st : styles)
            if (r.s.group == st.group) return st.colour;
        return "#000000";
    };

    std::ostringstream g;
    g << "# Accuracy against cost from accuracy.csv (cellsim bench accuracy); restyle freely.\n"
         "set terminal pngcairo size " << kWidth << "," << kHeight << " font 'DejaVu Sans,15' linewidth 2\n"
         "set output 'pareto.png'\n"
         "set datafile separator ','\n"
         "set termoption noenhanced\n"
         "set logscale xy\nset grid xtics ytics mxtics mytics\n"
         "set lmargin at screen " << kLeft << "\nset rmargin at screen " << kRight << "\n"
         "set bmargin at screen " << kBottom << "\nset tmargin at screen " << kTop << "\n"
         "set xrange [" << ax.x0 << ":" << ax.x1 << "]\nset yrange [" << ax.y0 << ":" << ax.y1 << "]\n"
         "set key top left font ',13' box opaque\n"
         "set title \"Accuracy against cost: the worst error of each run ("
      << (dried ? "fresh cell and dried state" : "fresh cell") << "), Pareto front joined\\n"
         "(at the finest N_f the dried-area error is the Richardson estimate of the resolution error)\" font ',14'\n"
         "set xlabel 'wall time of the run [s] (one core; "
      << (dried ? "fresh cell to steady state + drying to -0.75 MPa" : "fresh cell to steady state") << ")'\n"
         "set ylabel 'worst error [%] (turgor, Young-Laplace, hoop strain, X/X0, vs finest)'\n";
    // Labels: front points first, then the presets, then the rest; the key (top left) is kept clear.
    const Box area{kLeft * kWidth, kBottom * kHeight, kRight * kWidth, kTop * kHeight};
    std::vector<Box> taken = {{area.x0, area.y1 - 175, area.x0 + 230, area.y1}};  // the key
    for (const Result* r : shown) {
        const double px = ax.px(r->total_wall_s), py = ax.py(r->worst), m = r->pareto ? 15 : 9;
        taken.push_back({px - m, py - m, px + m, py + m});
    }
    auto rank = [](const Result* r) { return r->pareto ? 0 : r->s.group == "preset" ? 1 : 2; };
    std::vector<const Result*> order;
    for (int k = 0; k < 3; ++k)
        for (const Result* r : shown)
            if (rank(r) == k) order.push_back(r);
    int tag = 1;
    for (const Result* r : order) {
        const std::string text = r->label();
        const double px = ax.px(r->total_wall_s), py = ax.py(r->worst);
        Box b{};
        const Placed at = place(px, py, kCharW * static_cast<double>(text.size()), r->pareto ? 19 : 12, taken, area, b);
        taken.push_back(b);
        g << "set label " << ++tag << " '" << text << "' at " << r->total_wall_s << "," << r->worst << " " << at.align
          << " offset screen " << at.dx / kWidth << "," << at.dy / kHeight << " font ',11' tc rgb '" << colourOf(*r)
          << "' front\n";
    }
    g << "$front << EOD\n";
    for (const Result* r : front) g << r->total_wall_s << "," << r->worst << "\n";  // the separator is ','
    g << "EOD\n";
    g << "plot $front using 1:2 with lines lw 3 lc rgb '#aaaaaa' title 'Pareto front', \\\n"
         "     $front using 1:2 with points pt 6 ps 3.2 lw 2 lc rgb '#c0392b' title 'on the front'";
    for (const Style& st : styles) {
        if (std::none_of(rs.begin(), rs.end(), [&](const Result& r) { return r.s.group == st.group; })) continue;
        g << ", \\\n     'accuracy.csv' using (strcol('group') eq '" << st.group
          << "' ? column('wall_s_total') : 1/0):'worst_error_pct' with points pt " << st.point_type
          << " ps 1.8 lc rgb '" << st.colour << "' title '" << st.group << "'";
    }
    g << "\n";
    return g.str();
}

void printTable(const std::vector<Result>& rs, const StudyFits& fits) {
    std::printf("\n%-22s %5s %4s %6s %8s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %9s %6s %s\n", "run", "N_f", "N_w",
                "dt/lim", "turgor%", "YL%", "hoop%", "X%", "A_fin%", "Adry_f%", "Adry_R%", "worst%", "s/us",
                "s_steady", "total_s", "pstep/s", "pareto", "status");
    auto f = [](double v, const char* fmt) {
        char b[32];
        if (!std::isfinite(v)) return std::string("-");
        std::snprintf(b, sizeof b, fmt, v);
        return std::string(b);
    };
    for (const Result& r : rs)
        std::printf("%-22s %5zu %4zu %6s %8s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %9s %6s %s\n", r.label().c_str(),
                    r.n_f, r.n_w, f(r.dt_fraction, "%.2f").c_str(), f(r.e_turgor, "%+.3f").c_str(),
                    f(r.e_yl, "%+.2f").c_str(), f(r.e_hoop, "%+.2f").c_str(), f(r.e_X, "%+.3f").c_str(),
                    f(r.e_area_fine, "%+.2f").c_str(), f(r.e_dried_area_fine, "%+.2f").c_str(),
                    f(r.e_dried_area_est, "~%.2f").c_str(), f(r.worst, "%.2f").c_str(), f(r.s_per_us, "%.4f").c_str(),
                    f(r.s_to_steady, "%.2f").c_str(), f(r.total_wall_s, "%.1f").c_str(),
                    f(r.particle_steps_per_s, "%.3g").c_str(), r.pareto ? "*" : "", r.status.c_str());
    if (fits.yl.n >= 3) std::printf("\nconvergence with the fluid spacing (resolution runs), |error| ~ Delta^p:\n");
    const std::pair<const char*, const LineFit*> conv[] = {{"Young-Laplace", &fits.yl}, {"hoop strain", &fits.hoop},
                                                           {"area vs finest", &fits.area},
                                                           {"dried A/A0 vs finest", &fits.dried_area},
                                                           {"worst", &fits.worst}};
    // A line through two points fits anything: fits are printed from three runs on (not in --quick).
    for (const auto& [name, fit] : conv)
        if (fit->n >= 3) std::printf("  %-22s p = %+.2f  (R2 %.2f, %d runs)\n", name, fit->slope, fit->r2, fit->n);
    if (std::isfinite(fits.richardson_pct))
        std::printf("Richardson estimate of the finest resolution's own dried A/A0 error: %.2f %%\n",
                    fits.richardson_pct);
    if (fits.cost.n >= 3)
        std::printf("cost law: wall s per simulated us ~ N_f^a, a = %.2f (R2 %.3f, %d runs; expected 1.5 in 2-D)\n",
                    fits.cost.slope, fits.cost.r2, fits.cost.n);
    if (fits.cost_big.n >= 3)
        std::printf("          over N_f >= 500 only: a = %.2f (R2 %.3f, %d runs)\n", fits.cost_big.slope,
                    fits.cost_big.r2, fits.cost_big.n);
}

int benchAccuracy(bool quick, const std::string& out_dir) {
    const fs::path out(out_dir);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError("--out " + out_dir + ": cannot create directory");
    const std::vector<Setting> points = studyPoints(quick);
    const bool dried = !quick;
    // Every point's input is valid before anything runs (a bad setting must not waste the study).
    for (const Setting& s : points) {
        for (Scene sc : {loadScene(resolveScene("fresh_cell")), driedScene()}) s.apply(sc);
    }
    const auto t0 = Clock::now();
    std::vector<Result> results;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto ti = Clock::now();
        results.push_back(runPoint(points[i], dried));
        std::fprintf(stderr, "  [%zu/%zu] %-16s %6.1f s  %s\n", i + 1, points.size(), points[i].label().c_str(),
                     std::chrono::duration<double>(Clock::now() - ti).count(), results.back().status.c_str());
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const StudyFits fits = compare(results);
    writeFileAtomic((out / "accuracy.csv").string(), csv(results, dried));
    writeFileAtomic((out / "pareto.gp").string(), gnuplotScript(results, dried));
    std::printf("wrote %s\nwrote %s\n", (out / "accuracy.csv").c_str(), (out / "pareto.gp").c_str());
    if (runProgram({"gnuplot", "pareto.gp"}, out, out / "gnuplot.log") == 0) std::printf("wrote %s\n", (out / "pareto.png").c_str());
    else std::fprintf(stderr, "bench: gnuplot failed or is missing (see %s); the CSV and script are written\n",
                      (out / "gnuplot.log").c_str());
    printTable(results, fits);
    std::printf("%zu runs in %.1f s wall\n", results.size(), wall_s);
    // Exit status 3 when a run went unstable (a run that is only slow to settle is reported, not failed).
    for (const Result& r : results)
        if (r.status.find("unstable") != std::string::npos) return 3;
    return 0;
}

}  // namespace

std::function<int()> addBenchAccuracyCommand(CLI::App& bench) {
    auto quick = std::make_shared<bool>(false);
    auto out = std::make_shared<std::string>();
    CLI::App* acc = bench.add_subcommand(
        "accuracy", "resolution, time step, kernel and density method against analytic references and cost");
    acc->add_flag("--quick", *quick, "two coarse points, fresh cell only (under a minute; for CI)");
    acc->add_option("--out", *out, "output directory: accuracy.csv, pareto.gp, pareto.png")->required();
    return [acc, quick, out]() -> int {
        if (!acc->parsed()) return kExitInput;
        return runCommand("bench accuracy", [&] { return benchAccuracy(*quick, *out); });
    };
}

}  // namespace cellsim::app
