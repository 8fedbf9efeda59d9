// cellsim bench throughput: the full cell step (every default effect of fresh_cell, neighbour rebuilds
// included) at several resolutions, and the fresh tissue of 1 to 37 cells; particle-steps per second, ns per
// fluid pair, and the share of each phase.
// Timings are printed and written, never asserted (they depend on the machine and its load). With --results the
// run is also kept as <DIR>/<machine>/throughput.csv, each row naming the CPU, core count, date and commit.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/machine_info.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/scene/presets.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

// fresh_cell at N_f fluid particles, the wall and the contact scaled with the fluid spacing by the resolution
// rule (resolutionOverrides, as assets/scenes/hard/fine.toml), dt at 90 % of the limit, `threads` threads inside
// the step. The scene's wall mass scaling stays: this is the cost of the step as fresh_cell runs it.
Scene sceneAt(int n_fluid, int threads) {
    Scene s = loadScene(resolveScene("fresh_cell"));
    for (const std::string& o : resolutionOverrides(s, n_fluid)) applyOverride(s, o);
    applyOverride(s, "numerics.dt_mode=follow_limit");
    applyOverride(s, "numerics.dt_safety=0.9");
    applyOverride(s, "numerics.threads=" + std::to_string(threads));
    return s;
}

// tissue_fresh with `rings` rings of cells around the centre (0, 1, 2, 3: 1, 7, 19, 37 cells), as the scene runs
// it (its own resolution and time step), on `threads` threads.
Scene tissueAt(int rings, int threads) {
    Scene s = loadScene(resolveScene("tissue_fresh"));
    applyOverride(s, "tissue.rings=" + std::to_string(rings));
    applyOverride(s, "numerics.threads=" + std::to_string(threads));
    return s;
}

struct Result {
    int n_fluid = 0, n_wall = 0, cells = 1, threads = 1;
    std::uint64_t steps = 0;
    double wall_s = 0, pairs = 0, pair_pass_s = 0;
    double cpu_s = 0;  // CPU time of the process over the timed steps [s]: on a shared machine, with one thread,
                       // the cost of the steps without the time other work took the core
    std::uint64_t rebuilds = 0;  // neighbour list rebuilds during the timed steps
    double worker_lane_share = 0;  // lanes of the pair pass the worker thread ran (the caller ran the rest)
    std::array<double, kPhaseCount> phase_s{};
    std::vector<std::pair<std::string, double>> effect_s;  // wall time inside each effect [s]
};

Result measure(Scene scene, std::uint64_t steps) {
    Simulation sim(std::move(scene));
    sim.run(200);  // past the first neighbour build and the start transient of the lists
    const auto phases0 = sim.phaseSeconds();
    const double pair_pass0 = sim.pairPassSeconds();
    const std::uint64_t rebuilds0 = sim.neighbourRebuilds();
    std::vector<double> effect0;
    for (const auto& e : sim.effectStats()) effect0.push_back(e.seconds);
    double pairs = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (std::uint64_t i = 0; i < steps; ++i) {
        sim.step();
        pairs += static_cast<double>(sim.activeFluidPairs());
    }
    Result r;
    r.n_fluid = static_cast<int>(sim.world().fluid.size());
    r.n_wall = static_cast<int>(sim.world().wall.size());
    r.cells = static_cast<int>(std::max<std::size_t>(1, sim.world().wall.rings()));
    r.threads = sim.threads();
    r.steps = steps;
    r.pair_pass_s = sim.pairPassSeconds() - pair_pass0;
    r.rebuilds = sim.neighbourRebuilds() - rebuilds0;
    if (const WorkerPool* pool = sim.pool(); pool && pool->lanesRun() > 0)
        r.worker_lane_share = static_cast<double>(pool->lanesRunByWorkers()) / static_cast<double>(pool->lanesRun());
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    r.pairs = pairs / static_cast<double>(steps);
    for (int p = 0; p < kPhaseCount; ++p) r.phase_s[p] = sim.phaseSeconds()[p] - phases0[p];
    for (std::size_t i = 0; i < sim.effectStats().size(); ++i)
        r.effect_s.emplace_back(sim.effectStats()[i].name, sim.effectStats()[i].seconds - effect0[i]);
    return r;
}

fs::path createDirectory(const std::string& option, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError(option + " " + dir.string() + ": cannot create directory");
    return dir;
}

struct ThroughputArgs {
    bool quick = false, tissue_only = false;
    int repeat = 1;
    std::string out, results, machine;
};

int throughput(const ThroughputArgs& a) {
    // Both directories are made before the first timed run, so a bad path costs no benchmark time.
    const MachineInfo machine = currentMachine();
    const fs::path out_dir = a.out.empty() ? fs::path() : createDirectory("--out", a.out);
    const fs::path results_dir =
        a.results.empty() ? fs::path()
                          : createDirectory("--results", fs::path(a.results) /
                                                             (a.machine.empty() ? machineDirectoryName(machine) : a.machine));
    const bool quick = a.quick;
    const int repeat = a.repeat;
    std::ostringstream header, csv;  // csv: the rows
    header << "n_fluid,threads,particle_steps_per_s,ns_per_pair,steps,wall_s,fluid_pairs,speedup";
    for (int p = 0; p < kPhaseCount; ++p) header << ",share_" << phaseName(static_cast<Phase>(p));
    header << ",share_pair_pass,worker_lane_share,scene,cells,n_wall,cpu_s";
    if (repeat > 1)
        std::printf("best of %d runs per row, 1 and 2 threads alternated (a single run scatters with the load)\n",
                    repeat);
    std::printf("%8s %8s %14s %9s %8s %8s  phase shares: predict neighbours density forces integrate transport "
                "(pair pass, part of forces)\n",
                "n_fluid", "threads", "part-steps/s", "ns/pair", "steps", "speedup");
    // The single cell at three resolutions, then the tissue from 1 to 37 cells (its cost per particle-step should
    // not grow with the cell count: every search and sum is local).
    struct Point {
        bool tissue;
        int size;  // N_f of the cell, or the tissue's rings
        std::uint64_t steps;
    };
    std::vector<Point> runs;
    if (!a.tissue_only) {
        if (quick) runs = {{false, 500, 1000}, {false, 2000, 200}};
        else runs = {{false, 500, 5000}, {false, 2000, 1500}, {false, 8000, 400}};
    }
    if (!quick) {
        const std::uint64_t tissue_steps[] = {3000, 600, 250, 120};
        for (int rings = 0; rings <= 3; ++rings) runs.push_back({true, rings, tissue_steps[rings]});
    }
    double one_cell_s_per_particle_step = 0;  // the 1-cell tissue on one thread
    for (const Point& pt : runs) {
        std::array<Result, 2> best;
        for (int rep = 0; rep < repeat; ++rep)
            for (int t = 0; t < 2; ++t) {
                Result r = measure(pt.tissue ? tissueAt(pt.size, t + 1) : sceneAt(pt.size, t + 1), pt.steps);
                if (rep == 0 || r.wall_s < best[static_cast<std::size_t>(t)].wall_s)
                    best[static_cast<std::size_t>(t)] = std::move(r);
            }
        double one_thread_pps = 0;
        for (int threads : {1, 2}) {
            const Result& r = best[static_cast<std::size_t>(threads - 1)];
            const double pps = r.n_fluid * static_cast<double>(r.steps) / r.wall_s;
            if (threads == 1) one_thread_pps = pps;
            const double speedup = pps / one_thread_pps;
            const double ns_pair = r.wall_s / (static_cast<double>(r.steps) * r.pairs) * 1e9;
            double total = 0;
            for (double s : r.phase_s) total += s;
            csv << r.n_fluid << ',' << r.threads << ',' << pps << ',' << ns_pair << ',' << r.steps << ',' << r.wall_s
                << ',' << r.pairs << ',' << speedup;
            if (pt.tissue)
                std::printf("tissue, %d cells, N_w = %d:\n", r.cells, r.n_wall);
            std::printf("%8d %8d %14.4g %9.3g %8llu %8.2f  ", r.n_fluid, r.threads, pps, ns_pair,
                        static_cast<unsigned long long>(r.steps), speedup);
            for (double s : r.phase_s) {
                csv << ',' << s / total;
                std::printf(" %5.1f%%", 100 * s / total);
            }
            csv << ',' << r.pair_pass_s / total << ',' << r.worker_lane_share << ',' << (pt.tissue ? "tissue" : "cell")
                << ',' << r.cells << ',' << r.n_wall << ',' << r.cpu_s << '\n';
            std::printf("  (%4.1f%%)", 100 * r.pair_pass_s / total);
            if (r.threads > 1) std::printf("  worker ran %.0f%% of the lanes", 100 * r.worker_lane_share);
            std::printf("\n");
            {  // where the time goes, per step
                const double per_step_us = 1e6 / static_cast<double>(r.steps);
                std::printf("%8s us/step: total %.1f, neighbours %.1f (%llu rebuilds), pair pass %.1f", "",
                            r.wall_s * per_step_us, r.phase_s[static_cast<std::size_t>(Phase::Neighbours)] * per_step_us,
                            static_cast<unsigned long long>(r.rebuilds), r.pair_pass_s * per_step_us);
                for (const auto& [name, s] : r.effect_s)
                    if (s * per_step_us >= 0.05) std::printf(", %s %.1f", name.c_str(), s * per_step_us);
                std::printf("\n");
            }
            if (pt.tissue) {
                // Linear scaling: the cost of one particle-step against the one-cell tissue's (one thread).
                const double s_ps = r.wall_s / (r.n_fluid * static_cast<double>(r.steps));
                const double cpu_ps = r.cpu_s / (r.n_fluid * static_cast<double>(r.steps));
                if (r.cells == 1 && threads == 1) one_cell_s_per_particle_step = s_ps;
                if (one_cell_s_per_particle_step > 0)
                    std::printf("%8s ns per particle-step %.1f (CPU %.1f), %.2f x the 1-cell tissue on one thread\n",
                                "", 1e9 * s_ps, 1e9 * cpu_ps, s_ps / one_cell_s_per_particle_step);
            }
        }
    }
    if (!out_dir.empty()) {
        const std::string path = (out_dir / "throughput.csv").string();
        writeFileAtomic(path, header.str() + "\n" + csv.str());
        std::printf("wrote %s\n", path.c_str());
    }
    if (!results_dir.empty()) {
        // The machine's columns first, the same on every row, so each row stands alone when files are joined.
        const std::string prefix = csvField(results_dir.filename().string()) + "," + csvField(machine.cpu_model) + "," +
                                   std::to_string(machine.logical_cpus) + "," + machine.date_utc + "," +
                                   csvField(machine.commit) + ",";
        std::string text = "machine,cpu_model,logical_cpus,date_utc,commit," + header.str() + "\n";
        std::istringstream rows(csv.str());
        for (std::string row; std::getline(rows, row);) text += prefix + row + "\n";
        const std::string path = (results_dir / "throughput.csv").string();
        writeFileAtomic(path, text);
        std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}

}  // namespace

std::function<int()> addBenchCommand(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "benchmarks: throughput (cost of a step), accuracy (against cost)");
    bench->require_subcommand(1);
    const std::function<int()> accuracy = addBenchAccuracyCommand(*bench);
    CLI::App* rim_command = nullptr;
    const std::function<int()> rim = addBenchRimCommand(*bench, rim_command);
    auto args = std::make_shared<ThroughputArgs>();
    CLI::App* tp = bench->add_subcommand("throughput", "full cell step at N_f = 500, 2000, 8000 and the tissue of 1-37 cells: particle-steps per second");
    tp->add_flag("--quick", args->quick, "two short points of the single cell (CI)");
    tp->add_flag("--tissue", args->tissue_only, "only the tissue rows: tissue_fresh with 1, 7, 19, 37 cells");
    tp->add_option("--repeat", args->repeat, "runs per row, the fastest kept (1 and 2 threads alternated)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    auto* out = tp->add_option("--out", args->out, "output directory (throughput.csv)");
    auto* results = tp->add_option("--results", args->results,
                                   "results folder: writes DIR/<machine>/throughput.csv with the CPU, core count, "
                                   "date and commit on every row (docs/performance.md)");
    tp->add_option("--machine", args->machine,
                   "the machine's folder name under --results (default: CPU model and core count, e.g. amd-epyc-2cpu)")
        ->needs(results)
        ->check(CLI::Validator(
            [](std::string& name) -> std::string {
                const bool plain = !name.empty() && name != "." && name != ".." &&
                                   name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                                       std::string::npos;
                return plain ? std::string() : "expected a folder name of letters, digits, '.', '_' or '-'";
            },
            "NAME"));
    tp->callback([out, results]() {
        if (out->count() == 0 && results->count() == 0) throw CLI::RequiredError("--out or --results");
    });
    return [tp, args, accuracy, rim, rim_command]() -> int {
        if (rim_command->parsed()) return rim();
        if (!tp->parsed()) return accuracy();
        return runCommand("bench throughput", [&] { return throughput(*args); });
    };
}

}  // namespace cellsim::app
