// cellsim bench accuracy: the accuracy-versus-cost study of engine/study/accuracy_study.hpp (docs/accuracy.md)
// over the fresh cell (assets/scenes/fresh_cell.toml) and a short water-potential drying
// (water_potential_drying.toml). Writes DIR/accuracy.csv (one row a run), DIR/pareto.gp and DIR/pareto.png
// (worst error against wall time, log-log, Pareto front marked), and prints a table with the fitted
// convergence order and cost law. --quick: N_f = 125 and 250, fresh cell only (CI).
// `accuracy` is a subcommand of `bench` (cmd_bench.cpp owns `bench` and calls addBenchAccuracyCommand).
// Runs are sequential on one thread so that the wall times are a one-core cost.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/child_process.hpp"
#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/scene/scene.hpp"
#include "engine/study/accuracy_study.hpp"
#include "engine/study/pareto_chart.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void printTable(const std::vector<AccuracyResult>& rs, const AccuracyFits& fits) {
    std::fputs(accuracyTable(rs, fits).c_str(), stdout);
}

int benchAccuracy(bool quick, const std::string& out_dir) {
    const fs::path out(out_dir);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError("--out " + out_dir + ": cannot create directory");
    const std::vector<AccuracySetting> points = accuracyStudyPoints(quick);
    const bool dried = !quick;
    const AccuracyScenes scenes{loadScene(resolveScene("fresh_cell")),
                                driedScene(loadScene(resolveScene("water_potential_drying")))};
    // Every point's input is valid before anything runs (a bad setting must not waste the study).
    checkAccuracyPoints(points, scenes);
    const auto t0 = Clock::now();
    std::vector<AccuracyResult> results;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto ti = Clock::now();
        results.push_back(runAccuracyPoint(points[i], scenes, dried));
        std::fprintf(stderr, "  [%zu/%zu] %-16s %6.1f s  %s\n", i + 1, points.size(), points[i].label().c_str(),
                     std::chrono::duration<double>(Clock::now() - ti).count(), results.back().status.c_str());
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const AccuracyFits fits = compareWithFinest(results);
    writeFileAtomic((out / "accuracy.csv").string(), accuracyCsv(results, dried));
    writeFileAtomic((out / "pareto.gp").string(), paretoGnuplotScript(accuracyParetoChart(results, dried)));
    std::printf("wrote %s\nwrote %s\n", (out / "accuracy.csv").c_str(), (out / "pareto.gp").c_str());
    plotWithGnuplot("bench", out, "pareto.gp", "pareto.png");
    printTable(results, fits);
    std::printf("%zu runs in %.1f s wall\n", results.size(), wall_s);
    // Exit status 3 when a run went unstable (a run that is only slow to settle is reported, not failed).
    return anyUnstable(results) ? 3 : 0;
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
