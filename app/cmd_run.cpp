// cellsim run: one scene, headless, to a time or through its whole protocol; writes timeseries.csv,
// stages.csv and summary.json into --out.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/scene_paths.hpp"
#include "engine/input_error.hpp"
#include "engine/output/run_outputs.hpp"
#include "engine/protocol.hpp"
#include "engine/scene.hpp"
#include "engine/simulation.hpp"

namespace cellsim::app {

namespace {

struct RunArgs {
    std::string scene, out;
    double until_s = -1;
    bool steady = false;
    bool allow_unstable_dt = false;
    std::vector<std::string> params;
};

// A state that can no longer be trusted: say which check failed, where, when.
std::string unstableDiagnosis(const Measurements& m) {
    std::ostringstream o;
    if (!m.finite) o << "non-finite position, velocity or density";
    else if (m.fluid_outside > 0) o << m.fluid_outside << " fluid particles outside the wall polygon";
    else if (m.wall_self_intersects) o << "the wall polygon crosses itself";
    o << " at step " << m.step << ", t = " << m.time_s << " s";
    return o.str();
}

bool healthy(const Measurements& m) { return m.finite && m.fluid_outside == 0 && !m.wall_self_intersects; }

int runScene(const RunArgs& a) {
    namespace fs = std::filesystem;
    const auto wall_start = std::chrono::steady_clock::now();
    Scene scene = loadScene(resolveScene(a.scene));
    for (const auto& p : a.params) applyOverride(scene, p);
    Simulation sim(std::move(scene), SimulationOptions{a.allow_unstable_dt});
    Protocol protocol(sim);

    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec || !fs::is_directory(a.out)) throw InputError("--out " + a.out + ": cannot create directory");
    const fs::path out(a.out);

    const StepBudget budget = sim.stepBudget();
    std::fprintf(stderr, "%s: %zu fluid particles, %zu wall beads, dt %.3g s (limit %.3g s: %s)\n",
                 sim.scene().name.c_str(), sim.world().fluid.size(), sim.world().wall.size(), budget.dt_s,
                 budget.limit_s, budget.binding.c_str());

    TimeseriesWriter timeseries((out / "timeseries.csv").string());
    const double interval = sim.scene().table("output").real("timeseries_interval_s");
    Measurements m = sim.measure();
    timeseries.write(m);
    double next_row = interval;
    const std::uint64_t target_steps =
        a.until_s >= 0 ? static_cast<std::uint64_t>(std::llround(a.until_s / sim.world().dt_s)) : ~0ull;
    Progress progress("cellsim run " + sim.scene().name);
    std::string stop = a.steady ? "protocol complete" : "until";
    int status = 0;
    while (true) {
        if (a.steady && protocol.done()) break;
        if (sim.world().step >= target_steps) break;
        const std::uint64_t left = target_steps - sim.world().step;
        if (!protocol.done()) {
            protocol.advance(left);
            m = protocol.last();
        } else {
            sim.run(std::min<std::uint64_t>(protocol.sampleSteps(), left));
            m = sim.measure();
        }
        if (!healthy(m)) {
            stop = "unstable: " + unstableDiagnosis(m);
            std::fprintf(stderr, "\ncellsim run: stopped, %s\n", stop.c_str() + 10);
            status = 3;
            break;
        }
        if (m.time_s >= next_row * (1 - 1e-9)) {
            timeseries.write(m);
            next_row += interval;
        }
        const std::size_t nstages = sim.scene().stages.size();
        const double fraction = a.steady ? static_cast<double>(protocol.stageIndex()) / static_cast<double>(nstages)
                                         : static_cast<double>(sim.world().step) / static_cast<double>(target_steps);
        std::ostringstream d;
        d.precision(4);
        d << "t " << m.time_s * 1e6 << " us  turgor " << m.turgor_Pa / 1e3 << " kPa  stage "
          << std::min(protocol.stageIndex() + 1, nstages) << "/" << nstages;
        progress.update(fraction, d.str());
    }
    progress.finish();
    timeseries.write(m);
    timeseries.commit();

    RunInfo info;
    info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    info.stop_reason = stop;
    info.steady = protocol.done() ? (!protocol.records().empty() && protocol.records().back().steady) : protocol.steady();
    writeFileAtomic((out / "stages.csv").string(), stagesCsv(protocol.records(), sim.world().height_m));
    writeFileAtomic((out / "summary.json").string(), summaryJson(sim, protocol, m, info));
    for (const auto& n : protocol.notes()) std::fprintf(stderr, "note: %s\n", n.c_str());
    std::fprintf(stderr, "%s: %llu steps, %.3g s simulated, %.2f s wall, turgor %.4g Pa, steady %s\n",
                 sim.scene().name.c_str(), static_cast<unsigned long long>(sim.world().step), sim.world().time_s,
                 info.wall_time_s, m.turgor_Pa, info.steady ? "yes" : "no");
    std::printf("wrote %s (one row per %.3g s)\nwrote %s (one row per stage)\nwrote %s\n",
                (out / "timeseries.csv").c_str(), interval, (out / "stages.csv").c_str(), (out / "summary.json").c_str());
    return status;
}

}  // namespace

std::function<int()> addRunCommand(CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand("run", "run a scene headless and write timeseries.csv, stages.csv, summary.json");
    cmd->add_option("--scene", args->scene, "scene file, or a name such as fresh_cell (see `cellsim scenes`)")->required();
    auto* until = cmd->add_option("--until", args->until_s, "stop at this simulated time since the scene began [s]")
                      ->check(CLI::PositiveNumber);
    auto* steady = cmd->add_flag("--steady", args->steady, "run the whole protocol, each stage to its end (steady state)");
    until->excludes(steady);
    cmd->add_option("--param", args->params, "override a parameter: table.key=value (repeatable)");
    cmd->add_option("--out", args->out, "output directory (created)")->required();
    cmd->add_flag("--allow-unstable-dt", args->allow_unstable_dt,
                  "run even when dt exceeds the stability limit (to test the health monitors)");
    return [cmd, args]() -> int {
        if (args->until_s < 0 && !args->steady) {
            std::cerr << "cellsim run: give --until SECONDS or --steady\n";
            return 2;
        }
        (void)cmd;
        try {
            return runScene(*args);
        } catch (const InputError& e) {
            std::cerr << "cellsim run: error: " << e.what() << "\n";
            return 2;
        }
    };
}

}  // namespace cellsim::app
