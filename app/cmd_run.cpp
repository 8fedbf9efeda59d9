// cellsim run: one scene, headless, to a time or through its whole protocol; writes timeseries.csv,
// stages.csv and summary.json into --out.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "app/output_folder.hpp"
#include "app/state_overrides.hpp"
#include "app/progress.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/cell_view.hpp"
#include "engine/core/input_error.hpp"
#include "engine/output/run_outputs.hpp"
#include "engine/output/vtk_writer.hpp"
#include "engine/scene/presets.hpp"
#include "engine/run/protocol.hpp"
#include "engine/run/runner.hpp"
#include "engine/run/state_file.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim::app {

namespace {

struct RunArgs {
    std::string scene, out, save_state, load_state, preset;
    double until_s = -1, vtk_every_s = 0;
    bool steady = false;
    bool allow_unstable_dt = false;
    bool check_only = false;
    std::vector<std::string> params;
};

int runScene(const RunArgs& a) {
    namespace fs = std::filesystem;
    const auto wall_start = std::chrono::steady_clock::now();
    // Every input and path is checked before anything runs or is written.
    if (!a.load_state.empty()) requireInputFile(a.load_state, "--load-state");
    if (!a.save_state.empty()) requireOutputFilePath(a.save_state, "--save-state");
    Scene scene = loadScene(resolveScene(a.scene));
    if (!a.preset.empty()) applyPreset(scene, a.preset);
    if (!a.load_state.empty()) {
        // A state of a per-case sweep continues with its own state's scene, as the sweep ran it.
        const std::optional<SceneRecord> saved = readStateSceneRecord(a.load_state);
        if (saved && saved->state_index >= 0 && static_cast<std::size_t>(saved->state_index) < scene.states.size()) {
            scene = sceneForState(scene, static_cast<std::size_t>(saved->state_index));
            std::fprintf(stderr, "note: %s is of sweep state %d ('%s'): loaded with that state's parameters\n",
                         a.load_state.c_str(), saved->state_index + 1, scene.stages.back().label.c_str());
        }
    }
    for (const auto& p : a.params) applyOverride(scene, p);
    if (!scene.preset.empty())
        std::fprintf(stderr, "preset %s: %s\n", scene.preset.c_str(), presetExpectation(requirePreset(scene.preset)).c_str());
    if (!scene.preset.empty() && !a.params.empty())
        std::fprintf(stderr, "preset %s: the --param changes were applied over it; its measured numbers may not hold\n",
                     scene.preset.c_str());
    const Scene wanted = scene;
    Runner runner(std::move(scene), SimulationOptions{a.allow_unstable_dt});
    if (!a.load_state.empty()) {
        runner.load(a.load_state);
        applySceneOverState(runner, wanted, a.params, a.load_state);
    }
    Simulation& sim = runner.sim();
    const RunTarget target{a.until_s, a.steady};
    if (target.reached(sim, runner.protocol()))
        throw InputError("--until " + std::to_string(a.until_s) + " s: the loaded state is already at t = " +
                         std::to_string(sim.world().time_s) + " s");
    requireAtLeastOneStep(a.vtk_every_s, sim.world().dt_s, "--vtk-every");

    if (a.check_only) return checkedOnly("run");
    OutputFolder folder(a.out, "run");
    folder.clear({"timeseries.csv", "cells.csv", "stages.csv", "summary.json", "last_good.state"});
    folder.clearMatching("cellsim", {".pvd", ".vtp"});
    const fs::path out(a.out);

    const StepBudget budget = sim.stepBudget();
    std::fprintf(stderr, "%s: %zu fluid particles, %zu wall beads, dt %.3g s (limit %.3g s: %s)\n",
                 sim.scene().name.c_str(), sim.world().fluid.size(), sim.world().wall.size(), budget.dt_s,
                 budget.limit_s, budget.binding.c_str());

    const bool tissue = isTissue(sim.world());
    TimeseriesWriter timeseries((out / "timeseries.csv").string(), tissue);
    std::unique_ptr<CellsWriter> cells;  // a tissue's cells, one row each per timeseries row
    if (tissue) cells = std::make_unique<CellsWriter>((out / "cells.csv").string());
    auto writeRow = [&](const Measurements& m) {
        const std::vector<double>& fresh = runner.protocol().freshCellWater();
        if (tissue) {
            const TissueReadout t = readTissue(sim.world(), readCells(sim.world(), fresh));
            timeseries.write(m, &t);
        } else {
            timeseries.write(m);
        }
        if (cells) cells->write(sim.world(), fresh);
    };
    std::unique_ptr<VtkSeries> vtk;  // ParaView output, scheduled by simulated time like the rows
    double next_vtk = 0;
    if (a.vtk_every_s > 0) {
        vtk = std::make_unique<VtkSeries>(a.out, "cellsim");
        vtk->write(runner.snapshot());
        next_vtk = (std::floor(sim.world().time_s / a.vtk_every_s + 1e-9) + 1) * a.vtk_every_s;
    }
    const double interval = sim.scene().table("output").real("timeseries_interval_s");
    writeRow(runner.last());
    // Rows fall on multiples of the interval since the scene began (also after --load-state).
    double next_row = interval > 0 ? (std::floor(sim.world().time_s / interval + 1e-9) + 1) * interval : 0;
    Progress progress("cellsim run " + sim.scene().name);
    const double start_s = sim.world().time_s;
    while (runner.advance(target)) {
        const Measurements& m = runner.last();
        if (m.time_s >= next_row * (1 - 1e-9)) {
            writeRow(m);
            next_row += interval;
        }
        if (vtk && m.time_s >= next_vtk * (1 - 1e-9)) {
            vtk->write(runner.snapshot());
            next_vtk += a.vtk_every_s;
        }
        const std::size_t nstages = sim.scene().stages.size();
        const double fraction =
            a.steady ? static_cast<double>(runner.protocol().stageIndex()) / static_cast<double>(nstages)
                     : (sim.world().time_s - start_s) / (a.until_s - start_s);
        std::ostringstream d;
        d.precision(4);
        d << "t " << m.time_s * 1e6 << " us  turgor " << m.turgor_Pa / 1e3 << " kPa  stage "
          << std::min(runner.protocol().stageIndex() + 1, nstages) << "/" << nstages;
        progress.update(fraction, d.str());
    }
    progress.finish();
    const Measurements& m = runner.last();
    writeRow(m);
    if (vtk && runner.healthy() && m.time_s >= next_vtk * (1 - 1e-9)) vtk->write(runner.snapshot());
    timeseries.commit();
    if (cells) cells->commit();

    RunInfo info;
    info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    int status = 0;
    std::vector<std::string> written = {(out / "timeseries.csv").string()};
    if (cells) written.push_back((out / "cells.csv").string());
    if (vtk) written.push_back(vtk->collection().path() + " (and the .vtp files it lists)");
    if (!runner.healthy()) {
        // Stop with a diagnosis and keep the last good state; nothing non-finite is written out.
        info.stop_reason = "unstable: " + runner.failure().message;
        const std::string state = (out / "last_good.state").string();
        writeStateFile(state, runner.lastGoodState());
        written.push_back(state);
        std::fprintf(stderr, "cellsim run: stopped, %s\nlast good state (t = %.6g s) saved to %s\n",
                     runner.failure().message.c_str(), m.time_s, state.c_str());
        status = 3;
    } else {
        info.stop_reason = a.steady ? "protocol complete" : "until";
        if (!a.save_state.empty()) {
            runner.save(a.save_state);
            written.push_back(a.save_state);
        }
    }
    const Protocol& protocol = runner.protocol();
    info.steady = protocol.done() ? (!protocol.records().empty() && protocol.records().back().steady) : protocol.steady();
    writeFileAtomic((out / "stages.csv").string(), stagesCsv(protocol.records(), sim.world().height_m));
    writeFileAtomic((out / "summary.json").string(), summaryJson(sim, protocol, m, runner.health(), info));
    written.push_back((out / "stages.csv").string());
    written.push_back((out / "summary.json").string());
    for (const auto& n : protocol.notes()) std::fprintf(stderr, "note: %s\n", n.c_str());
    std::fprintf(stderr, "%s: %llu steps, %.3g s simulated, %.2f s wall, turgor %.4g Pa, steady %s\n",
                 sim.scene().name.c_str(), static_cast<unsigned long long>(sim.world().step), sim.world().time_s,
                 info.wall_time_s, m.turgor_Pa, info.steady ? "yes" : "no");
    folder.complete();
    for (const auto& w : written) std::printf("wrote %s\n", w.c_str());
    return status;
}

}  // namespace

std::function<int()> addRunCommand(CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand("run", "run a scene headless and write timeseries.csv, stages.csv, summary.json");
    cmd->add_option("--scene", args->scene, "scene file, or a name such as fresh_cell (see `cellsim scenes`)")->required();
    auto* until = cmd->add_option("--until", args->until_s, "stop at this simulated time since the scene began [s]")
                      ->check(positiveSeconds(kMaxSimulatedTime_s));
    auto* steady = cmd->add_flag("--steady", args->steady, "run the whole protocol, each stage to its end (steady state)");
    until->excludes(steady);
    cmd->add_option("--preset", args->preset,
                    "accuracy preset: classroom, balanced or publication (docs/accuracy.md); --param wins over it");
    cmd->add_option("--param", args->params, "override a parameter: table.key=value (repeatable)");
    cmd->add_option("--out", args->out, "output directory (created)")->required();
    cmd->add_option("--vtk-every", args->vtk_every_s, "also write VTK files for ParaView this often [s]")
        ->check(positiveSeconds(kMaxSimulatedTime_s));
    cmd->add_option("--save-state", args->save_state, "write the final state here (binary, versioned, checksummed)");
    cmd->add_option("--load-state", args->load_state,
                    "continue from a state saved by --save-state; --until stays the time since the scene began");
    cmd->add_flag("--check", args->check_only, kCheckHelp);
    cmd->add_flag("--allow-unstable-dt", args->allow_unstable_dt,
                  "run even when dt exceeds the stability limit (to test the health monitors)");
    return [cmd, args]() -> int {
        (void)cmd;
        return runCommand("run", [&] {
            if (args->until_s < 0 && !args->steady) throw InputError("give --until SECONDS or --steady");
            return runScene(*args);
        });
    };
}

}  // namespace cellsim::app
