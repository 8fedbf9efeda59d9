#include "engine/study/accuracy_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/run/runner.hpp"

namespace cellsim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = AccuracyResult::kNaN;

// Analytic references.
constexpr double kTurgorRef_Pa = 300e3;     // -Pi of the fresh cell (seed Table 1)
constexpr double kHoopStrainRef = 0.012075; // neo-Hookean ring at 300 kPa: (1 - P R0/(G t_w))^(-1/4) - 1
constexpr double kDriedPsi_Pa = -0.75e6;    // external water potential of the dried state (drying stage 6)

double pct(double value, double ref) { return 100.0 * (value / ref - 1.0); }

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

RunOutcome runScene(Scene scene, const AccuracySetting& s) {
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

std::string num(double v) {
    if (!std::isfinite(v)) return "";  // an empty cell is "not measured"
    char b[32];
    std::snprintf(b, sizeof b, "%.8g", v);  // enough digits to recompute the "vs finest" errors
    return b;
}

void appendf(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& out, const char* format, ...) {
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    if (n > 0) {
        std::string b(static_cast<std::size_t>(n) + 1, '\0');
        std::vsnprintf(b.data(), b.size(), format, again);
        b.resize(static_cast<std::size_t>(n));
        out += b;
    }
    va_end(again);
}

}  // namespace

std::string AccuracySetting::label() const {
    std::ostringstream o;
    if (preset) o << preset->name;
    else if (group == "resolution") o << "N" << fluid_particles;
    else if (group == "time_step") o << "dt" << dt_fraction;
    else if (group == "kernel") o << kernel;
    else o << "shepard k" << shepard_interval << (shepard_form == "filter" ? "" : " sum");
    return o.str();
}

std::vector<std::string> AccuracySetting::overrides() const {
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

void AccuracySetting::apply(Scene& scene) const {
    if (preset) return applyPreset(scene, *preset);
    for (const std::string& o : resolutionOverrides(scene, fluid_particles)) applyOverride(scene, o);
    for (const std::string& o : physicalWallMassOverrides(scene)) applyOverride(scene, o);
    useDensityEffect(scene, density);
    for (const std::string& o : overrides()) applyOverride(scene, o);
}

std::vector<AccuracySetting> accuracyStudyPoints(bool quick) {
    std::vector<AccuracySetting> pts;
    auto add = [&](AccuracySetting s) { pts.push_back(std::move(s)); };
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
        AccuracySetting s{"preset", p.fluid_particles};
        s.preset = &p;
        add(s);
    }
    return pts;
}

Scene driedScene(Scene s) {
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

void checkAccuracyPoints(const std::vector<AccuracySetting>& points, const AccuracyScenes& scenes) {
    for (const AccuracySetting& s : points)
        for (Scene sc : {scenes.fresh_cell, scenes.dried}) s.apply(sc);
}

std::string AccuracyResult::label() const {
    return s.label() + (reference ? " (reference)" : at_finest ? " (finest N_f)" : "");
}

AccuracyResult runAccuracyPoint(const AccuracySetting& s, const AccuracyScenes& scenes, bool dried) {
    AccuracyResult r;
    r.s = s;
    const RunOutcome f = runScene(scenes.fresh_cell, s);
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
    const RunOutcome d = runScene(scenes.dried, s);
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

double richardsonErrorPct(double fine, double coarse, double fine_spacing_m, double coarse_spacing_m, double order) {
    const double ratio = std::pow(coarse_spacing_m / fine_spacing_m, order) - 1.0;
    return 100.0 * std::abs(fine - coarse) / ratio / fine;
}

AccuracyFits compareWithFinest(std::vector<AccuracyResult>& rs) {
    AccuracyFits fits;
    std::vector<AccuracyResult*> res;  // usable resolution runs, coarse to fine
    for (AccuracyResult& r : rs)
        if (r.s.group == "resolution" && r.usable()) res.push_back(&r);
    std::sort(res.begin(), res.end(), [](const AccuracyResult* a, const AccuracyResult* b) { return a->n_f < b->n_f; });
    AccuracyResult* fine = res.empty() ? nullptr : res.back();
    if (fine) fine->reference = true;
    for (AccuracyResult& r : rs) {
        r.at_finest = fine && r.n_f == fine->n_f;
        if (fine && !r.at_finest) {
            r.e_area_fine = pct(r.area_m2, fine->area_m2);
            r.e_turgor_fine = pct(r.turgor_Pa, fine->turgor_Pa);
            r.e_dried_area_fine = pct(r.A_over_A0, fine->A_over_A0);
        }
    }
    auto column = [&](auto get) {
        std::vector<double> v;
        for (const AccuracyResult* r : res) v.push_back(get(*r));
        return v;
    };
    const std::vector<double> dx = column([](const AccuracyResult& r) { return r.spacing_m; });
    fits.yl = logFit(dx, column([](const AccuracyResult& r) { return std::abs(r.e_yl); }));
    fits.hoop = logFit(dx, column([](const AccuracyResult& r) { return std::abs(r.e_hoop); }));
    fits.area = logFit(dx, column([](const AccuracyResult& r) { return std::abs(r.e_area_fine); }));
    fits.dried_area = logFit(dx, column([](const AccuracyResult& r) { return std::abs(r.e_dried_area_fine); }));
    if (res.size() >= 2 && fits.dried_area.n >= 3 && fits.dried_area.slope > 0) {
        const AccuracyResult& c = *res[res.size() - 2];
        fits.richardson_pct =
            richardsonErrorPct(fine->A_over_A0, c.A_over_A0, fine->spacing_m, c.spacing_m, fits.dried_area.slope);
    }
    for (AccuracyResult& r : rs) {
        if (r.at_finest && std::isfinite(r.A_over_A0)) r.e_dried_area_est = fits.richardson_pct;
        double worst = kNaN;
        for (double e : {r.e_turgor, r.e_yl, r.e_hoop, r.e_X, r.e_area_fine, r.e_turgor_fine, r.e_dried_area_fine,
                         r.e_dried_area_est})
            if (std::isfinite(e)) worst = std::isfinite(worst) ? std::max(worst, std::abs(e)) : std::abs(e);
        r.worst = worst;
    }
    fits.worst = logFit(dx, column([](const AccuracyResult& r) { return r.worst; }));
    const std::vector<double> nf = column([](const AccuracyResult& r) { return static_cast<double>(r.n_f); });
    const std::vector<double> cost = column([](const AccuracyResult& r) { return r.s_per_us; });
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
    auto same = [](const AccuracyResult& a, const AccuracyResult& b) {
        return a.n_f == b.n_f && a.dt_fraction == b.dt_fraction && a.kernel == b.kernel && a.density == b.density &&
               a.shepard_interval == b.shepard_interval && a.shepard_form == b.shepard_form;
    };
    for (AccuracyResult& a : rs) {
        if (!a.usable() || !std::isfinite(a.worst)) continue;
        a.pareto = true;
        for (const AccuracyResult& b : rs) {
            if (&a == &b || !b.usable() || !std::isfinite(b.worst) || same(a, b)) continue;
            const bool no_worse = b.total_wall_s <= a.total_wall_s && b.worst <= a.worst;
            const bool better = b.total_wall_s < a.total_wall_s || b.worst < a.worst;
            if (no_worse && better) a.pareto = false;
        }
    }
    return fits;
}

const std::vector<std::string>& accuracyCsvColumns() {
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

std::string accuracyCsv(const std::vector<AccuracyResult>& rs, bool dried) {
    std::ostringstream o;
    for (std::size_t i = 0; i < accuracyCsvColumns().size(); ++i) o << (i ? "," : "") << accuracyCsvColumns()[i];
    o << "\n";
    for (const AccuracyResult& r : rs) {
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

ParetoChart accuracyParetoChart(const std::vector<AccuracyResult>& rs, bool dried) {
    ParetoChart c;
    c.comment = "Accuracy against cost from accuracy.csv (cellsim bench accuracy); restyle freely.";
    c.title = std::string("Accuracy against cost: the worst error of each run (") +
              (dried ? "fresh cell and dried state" : "fresh cell") +
              "), Pareto front joined\\n"
              "(at the finest N_f the dried-area error is the Richardson estimate of the resolution error)";
    c.x_label = std::string("wall time of the run [s] (one core; ") +
                (dried ? "fresh cell to steady state + drying to -0.75 MPa" : "fresh cell to steady state") + ")";
    c.y_label = "worst error [%] (turgor, Young-Laplace, hoop strain, X/X0, vs finest)";
    c.csv_file = "accuracy.csv";
    c.group_column = "group";
    c.x_column = "wall_s_total";
    c.y_column = "worst_error_pct";
    c.png_file = "pareto.png";
    const ChartGroup styles[] = {{"resolution", "#1f4e9c", 7}, {"time_step", "#2e8b57", 7}, {"kernel", "#d2691e", 7},
                                 {"density", "#8e44ad", 7},    {"preset", "#000000", 5}};
    for (const ChartGroup& st : styles)
        if (std::any_of(rs.begin(), rs.end(), [&](const AccuracyResult& r) { return r.s.group == st.name; }))
            c.groups.push_back(st);
    // Off the front, the presets are labelled before the other points.
    for (const AccuracyResult& r : rs)
        c.points.push_back({r.s.group, r.label(), r.total_wall_s, r.worst, r.pareto, r.s.group == "preset" ? 0 : 1});
    return c;
}

std::string accuracyTable(const std::vector<AccuracyResult>& rs, const AccuracyFits& fits) {
    std::string out;
    appendf(out, "\n%-22s %5s %4s %6s %8s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %9s %6s %s\n", "run", "N_f", "N_w",
          "dt/lim", "turgor%", "YL%", "hoop%", "X%", "A_fin%", "Adry_f%", "Adry_R%", "worst%", "s/us", "s_steady",
          "total_s", "pstep/s", "pareto", "status");
    auto f = [](double v, const char* fmt) {
        char b[32];
        if (!std::isfinite(v)) return std::string("-");
        std::snprintf(b, sizeof b, fmt, v);
        return std::string(b);
    };
    for (const AccuracyResult& r : rs)
        appendf(out, "%-22s %5zu %4zu %6s %8s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %9s %6s %s\n", r.label().c_str(), r.n_f,
              r.n_w, f(r.dt_fraction, "%.2f").c_str(), f(r.e_turgor, "%+.3f").c_str(), f(r.e_yl, "%+.2f").c_str(),
              f(r.e_hoop, "%+.2f").c_str(), f(r.e_X, "%+.3f").c_str(), f(r.e_area_fine, "%+.2f").c_str(),
              f(r.e_dried_area_fine, "%+.2f").c_str(), f(r.e_dried_area_est, "~%.2f").c_str(),
              f(r.worst, "%.2f").c_str(), f(r.s_per_us, "%.4f").c_str(), f(r.s_to_steady, "%.2f").c_str(),
              f(r.total_wall_s, "%.1f").c_str(), f(r.particle_steps_per_s, "%.3g").c_str(), r.pareto ? "*" : "",
              r.status.c_str());
    if (fits.yl.n >= 3) appendf(out, "\nconvergence with the fluid spacing (resolution runs), |error| ~ Delta^p:\n");
    const std::pair<const char*, const LineFit*> conv[] = {{"Young-Laplace", &fits.yl}, {"hoop strain", &fits.hoop},
                                                           {"area vs finest", &fits.area},
                                                           {"dried A/A0 vs finest", &fits.dried_area},
                                                           {"worst", &fits.worst}};
    // A line through two points fits anything: fits are printed from three runs on (not in --quick).
    for (const auto& [name, fit] : conv)
        if (fit->n >= 3) appendf(out, "  %-22s p = %+.2f  (R2 %.2f, %d runs)\n", name, fit->slope, fit->r2, fit->n);
    if (std::isfinite(fits.richardson_pct))
        appendf(out, "Richardson estimate of the finest resolution's own dried A/A0 error: %.2f %%\n", fits.richardson_pct);
    if (fits.cost.n >= 3)
        appendf(out, "cost law: wall s per simulated us ~ N_f^a, a = %.2f (R2 %.3f, %d runs; expected 1.5 in 2-D)\n",
              fits.cost.slope, fits.cost.r2, fits.cost.n);
    if (fits.cost_big.n >= 3)
        appendf(out, "          over N_f >= 500 only: a = %.2f (R2 %.3f, %d runs)\n", fits.cost_big.slope, fits.cost_big.r2,
              fits.cost_big.n);
    return out;
}

bool anyUnstable(const std::vector<AccuracyResult>& rs) {
    return std::any_of(rs.begin(), rs.end(), [](const AccuracyResult& r) { return !r.usable(); });
}

}  // namespace cellsim
