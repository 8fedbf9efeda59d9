// `cellsim` with no arguments and no display: the headless main job on the default scene. It runs drying_cell
// through its whole protocol and writes, in ./cellsim-out/, PNG frames every 20 us of simulated time with their
// manifest, timeseries.csv, stages.csv, summary.json and figure3.png (the fresh state and the dried end state
// of the same run, side by side at the same scale).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/frame_export.hpp"
#include "app/fresh_end_figure.hpp"
#include "app/frame_manifest.hpp"
#include "app/output_folder.hpp"
#include "app/progress.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/output/run_outputs.hpp"
#include "engine/run/runner.hpp"

namespace cellsim::app {

int runMainJob(const std::string& scene_name, const std::string& out_dir) {
    namespace fs = std::filesystem;
    return runCommand("", [&] {
        const auto start = std::chrono::steady_clock::now();
        Runner runner(loadScene(resolveScene(scene_name)));
        Simulation& sim = runner.sim();
        OutputFolder folder(out_dir, "(the headless main job)");
        folder.clearMatching("frame_", {".png"});
        folder.clear({"manifest.csv", "timeseries.csv", "stages.csv", "summary.json", "figure3.png"});
        const fs::path out(out_dir);
        std::fprintf(stderr, "cellsim: headless main job: scene %s -> %s/\n", sim.scene().name.c_str(), out_dir.c_str());
        render::RenderOptions options;
        options.width_px = options.height_px = 800;
        FrameManifest manifest((out / "manifest.csv").string());  // outlives the exporter that adds to it
        FrameExporter frames(options);
        TimeseriesWriter timeseries((out / "timeseries.csv").string());
        const double every_s = 20e-6, row_s = sim.scene().table("output").real("timeseries_interval_s");
        double next_frame = 0, next_row = 0;
        int frame = 0;
        FreshCapture fresh;
        Progress progress("cellsim " + sim.scene().name);
        while (true) {
            const Measurements& m = runner.last();
            if (m.time_s >= next_row * (1 - 1e-9)) {
                timeseries.write(m);
                next_row += row_s;
            }
            if (m.time_s >= next_frame * (1 - 1e-9)) {
                const Snapshot s = runner.snapshot();
                char name[32];
                std::snprintf(name, sizeof name, "frame_%06d.png", frame++ % 1000000);
                frames.enqueue(s, out / name, [&manifest, line = FrameManifest::line(name, s)] { manifest.add(line); });
                next_frame += every_s;
            }
            fresh.observe(runner);
            const std::size_t n = sim.scene().stages.size();
            std::ostringstream d;
            d.precision(3);
            d << "stage " << std::min(runner.protocol().stageIndex() + 1, n) << "/" << n << "  t "
              << m.time_s * 1e6 << " us  X/X0 " << runner.snapshot().moisture_ratio << "  " << frame << " frames";
            progress.update(static_cast<double>(runner.protocol().stageIndex()) / static_cast<double>(n), d.str());
            if (!runner.advance(RunTarget{-1, true})) break;
        }
        progress.finish();
        timeseries.write(runner.last());
        timeseries.commit();
        frames.flush();
        RunInfo info;
        info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        info.stop_reason = runner.healthy() ? "protocol complete" : "unstable: " + runner.failure().message;
        info.steady = !runner.protocol().records().empty() && runner.protocol().records().back().steady;
        writeFileAtomic((out / "stages.csv").string(), stagesCsv(runner.protocol().records(), sim.world().height_m));
        writeFileAtomic((out / "summary.json").string(),
                        summaryJson(sim, runner.protocol(), runner.last(), runner.health(), info));
        if (fresh.have && runner.healthy())
            writeFreshEndFigure(out, fresh.snapshot, runner.snapshot(), render::RenderOptions{}, false);
        folder.complete();
        std::printf("wrote %d frames %s/frame_*.png and %s/manifest.csv\n", frame, out_dir.c_str(), out_dir.c_str());
        for (const char* f : {"timeseries.csv", "stages.csv", "summary.json", "figure3.png"})
            if (fs::exists(out / f)) std::printf("wrote %s\n", (out / f).c_str());
        std::printf("%s in %.1f s: X/X0 %.3f, A/A0 %.3f\n", info.stop_reason.c_str(), info.wall_time_s,
                    runner.snapshot().moisture_ratio, runner.snapshot().area_ratio);
        if (!runner.healthy()) {
            std::fprintf(stderr, "cellsim: stopped, %s\n", runner.failure().message.c_str());
            return kExitUnstable;
        }
        return kExitOk;
    });
}

}  // namespace cellsim::app
