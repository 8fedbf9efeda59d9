// cellsim bench throughput: the full cell step (every default effect of fresh_cell, neighbour rebuilds
// included) at several resolutions; particle-steps per second, ns per fluid pair, and the share of each phase.
// Timings are printed and written, never asserted (they depend on the machine and its load).
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/input_error.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/scene.hpp"
#include "engine/simulation.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

// fresh_cell at N_f fluid particles; the wall and the contact scale with the fluid spacing as in
// assets/scenes/hard/fine.toml (N_w = 100 sqrt(N_f/500); r0, r_c, f0 in proportion), dt at 90 % of the limit,
// `threads` threads inside the step.
Scene sceneAt(int n_fluid, int threads) {
    Scene s = loadScene(resolveScene("fresh_cell"));
    const double scale = std::sqrt(n_fluid / 500.0);
    auto set = [&](const std::string& a) { applyOverride(s, a); };
    // Full precision: std::to_string keeps 6 decimals, which rounds 1.5e-6 m to 2e-6 m.
    auto num = [](double v) {
        std::ostringstream o;
        o.precision(17);
        o << v;
        return o.str();
    };
    set("geometry.fluid_particles=" + std::to_string(n_fluid));
    set("geometry.wall_beads=" + std::to_string(static_cast<int>(std::lround(100 * scale))));
    set("wall_fluid_contact.zero_force_distance_m=" + num(3e-6 / scale));
    set("wall_fluid_contact.cutoff_m=" + num(6e-6 / scale));
    set("wall_fluid_contact.strength_N=" + num(6e-5 / scale));
    set("numerics.dt_mode=follow_limit");
    set("numerics.dt_safety=0.9");
    set("numerics.threads=" + std::to_string(threads));
    return s;
}

struct Result {
    int n_fluid = 0, threads = 1;
    std::uint64_t steps = 0;
    double wall_s = 0, pairs = 0, pair_pass_s = 0;
    std::uint64_t rebuilds = 0;  // neighbour list rebuilds during the timed steps
    double worker_lane_share = 0;  // lanes of the pair pass the worker thread ran (the caller ran the rest)
    std::array<double, kPhaseCount> phase_s{};
    std::vector<std::pair<std::string, double>> effect_s;  // wall time inside each effect [s]
};

Result measure(int n_fluid, int threads, std::uint64_t steps) {
    Simulation sim(sceneAt(n_fluid, threads));
    sim.run(200);  // past the first neighbour build and the start transient of the lists
    const auto phases0 = sim.phaseSeconds();
    const double pair_pass0 = sim.pairPassSeconds();
    const std::uint64_t rebuilds0 = sim.neighbourRebuilds();
    std::vector<double> effect0;
    for (const auto& e : sim.effectStats()) effect0.push_back(e.seconds);
    double pairs = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0; i < steps; ++i) {
        sim.step();
        pairs += static_cast<double>(sim.activeFluidPairs());
    }
    Result r;
    r.n_fluid = static_cast<int>(sim.world().fluid.size());
    r.threads = sim.threads();
    r.steps = steps;
    r.pair_pass_s = sim.pairPassSeconds() - pair_pass0;
    r.rebuilds = sim.neighbourRebuilds() - rebuilds0;
    if (const WorkerPool* pool = sim.pool(); pool && pool->lanesRun() > 0)
        r.worker_lane_share = static_cast<double>(pool->lanesRunByWorkers()) / static_cast<double>(pool->lanesRun());
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.pairs = pairs / static_cast<double>(steps);
    for (int p = 0; p < kPhaseCount; ++p) r.phase_s[p] = sim.phaseSeconds()[p] - phases0[p];
    for (std::size_t i = 0; i < sim.effectStats().size(); ++i)
        r.effect_s.emplace_back(sim.effectStats()[i].name, sim.effectStats()[i].seconds - effect0[i]);
    return r;
}

int throughput(bool quick, int repeat, const std::string& out) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) throw InputError("--out " + out + ": cannot create directory");
    std::ostringstream csv;
    csv << "n_fluid,threads,particle_steps_per_s,ns_per_pair,steps,wall_s,fluid_pairs,speedup";
    for (int p = 0; p < kPhaseCount; ++p) csv << ",share_" << phaseName(static_cast<Phase>(p));
    csv << ",share_pair_pass,worker_lane_share\n";
    if (repeat > 1)
        std::printf("best of %d runs per row, 1 and 2 threads alternated (a single run scatters with the load)\n",
                    repeat);
    std::printf("%8s %8s %14s %9s %8s %8s  phase shares: predict neighbours density forces integrate transport "
                "(pair pass, part of forces)\n",
                "n_fluid", "threads", "part-steps/s", "ns/pair", "steps", "speedup");
    const std::vector<std::pair<int, std::uint64_t>> runs =
        quick ? std::vector<std::pair<int, std::uint64_t>>{{500, 1000}, {2000, 200}}
              : std::vector<std::pair<int, std::uint64_t>>{{500, 5000}, {2000, 1500}, {8000, 400}};
    for (const auto& [n, steps] : runs) {
        std::array<Result, 2> best;
        for (int rep = 0; rep < repeat; ++rep)
            for (int t = 0; t < 2; ++t) {
                Result r = measure(n, t + 1, steps);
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
            std::printf("%8d %8d %14.4g %9.3g %8llu %8.2f  ", r.n_fluid, r.threads, pps, ns_pair,
                        static_cast<unsigned long long>(r.steps), speedup);
            for (double s : r.phase_s) {
                csv << ',' << s / total;
                std::printf(" %5.1f%%", 100 * s / total);
            }
            csv << ',' << r.pair_pass_s / total << ',' << r.worker_lane_share << '\n';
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
        }
    }
    writeFileAtomic((fs::path(out) / "throughput.csv").string(), csv.str());
    std::printf("wrote %s\n", (fs::path(out) / "throughput.csv").c_str());
    return 0;
}

}  // namespace

std::function<int()> addBenchCommand(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "benchmarks: throughput (cost of a step), accuracy (against cost)");
    bench->require_subcommand(1);
    const std::function<int()> accuracy = addBenchAccuracyCommand(*bench);
    CLI::App* rim_command = nullptr;
    const std::function<int()> rim = addBenchRimCommand(*bench, rim_command);
    auto quick = std::make_shared<bool>(false);
    auto repeat = std::make_shared<int>(1);
    auto out = std::make_shared<std::string>();
    CLI::App* tp = bench->add_subcommand("throughput", "full cell step at N_f = 500, 2000, 8000: particle-steps per second");
    tp->add_flag("--quick", *quick, "two short points (CI)");
    tp->add_option("--repeat", *repeat, "runs per row, the fastest kept (1 and 2 threads alternated)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    tp->add_option("--out", *out, "output directory (throughput.csv)")->required();
    return [tp, quick, repeat, out, accuracy, rim, rim_command]() -> int {
        if (rim_command->parsed()) return rim();
        if (!tp->parsed()) return accuracy();
        try {
            return throughput(*quick, *repeat, *out);
        } catch (const InputError& e) {
            std::cerr << "cellsim bench: error: " << e.what() << "\n";
            return 2;
        }
    };
}

}  // namespace cellsim::app
