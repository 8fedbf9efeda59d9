// cellsim render: a scene run headless with PNG frames scheduled by simulated time and a manifest;
// cellsim figure3: the paper's figure 3, a fresh and a strongly dried cell side by side at the same scale.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/frame_export.hpp"
#include "app/frame_manifest.hpp"
#include "app/option_checks.hpp"
#include "app/output_folder.hpp"
#include "app/progress.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/output/vtk_writer.hpp"
#include "engine/scene/presets.hpp"
#include "engine/run/runner.hpp"
#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/side_by_side.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

// The frame names have six digits.
constexpr double kMaxFrames = 1e6;

struct RenderArgs {
    std::string scene, out, size = "1024x1024", field = "pressure", preset;
    double until_s = -1, every_s = 1e-6, vtk_every_s = 0;
    bool steady = false, check_only = false;
    std::vector<std::string> params;
};

int renderScene(const RenderArgs& a) {
    Scene scene = loadScene(resolveScene(a.scene));
    if (!a.preset.empty()) applyPreset(scene, a.preset);
    for (const auto& p : a.params) applyOverride(scene, p);
    if (!scene.preset.empty())
        std::fprintf(stderr, "preset %s: %s\n", scene.preset.c_str(), presetExpectation(requirePreset(scene.preset)).c_str());
    render::RenderOptions options;
    parseSize(a.size, options.width_px, options.height_px);
    options.field = fieldFromName(a.field);
    Runner runner(std::move(scene));
    const double dt_s = runner.sim().world().dt_s;
    requireAtLeastOneStep(a.every_s, dt_s, "--every");
    requireAtLeastOneStep(a.vtk_every_s, dt_s, "--vtk-every");
    if (a.until_s > 0 && a.until_s / a.every_s > kMaxFrames) {
        std::ostringstream o;
        o.precision(4);
        o << "--until " << a.until_s << " s with --every " << a.every_s << " s would write " << a.until_s / a.every_s
          << " frames, more than " << kMaxFrames << "; expected a larger --every";
        throw InputError(o.str());
    }

    if (a.check_only) return checkedOnly("render");
    OutputFolder folder(a.out, "render");
    const std::size_t old = folder.clearMatching("frame_", {".png"}) + folder.clear({"manifest.csv"}) +
                            folder.clearMatching("cellsim", {".pvd", ".vtp"});
    if (old > 0) std::fprintf(stderr, "cellsim render: removed %zu files of an earlier render in %s\n", old, a.out.c_str());
    const fs::path out(a.out);

    FrameManifest manifest((out / "manifest.csv").string());  // outlives the exporter that adds to it
    FrameExporter exporter(options);
    std::unique_ptr<VtkSeries> vtk;
    if (a.vtk_every_s > 0) vtk = std::make_unique<VtkSeries>(a.out, "cellsim");
    int frame = 0;
    double next_vtk = 0;
    auto emit = [&]() {
        const Snapshot s = runner.snapshot();
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.png", frame++);
        exporter.enqueue(s, out / name, [&manifest, line = FrameManifest::line(name, s)] { manifest.add(line); });
        if (vtk && s.time_s >= next_vtk * (1 - 1e-9)) {
            vtk->write(s);
            next_vtk += a.vtk_every_s;
        }
    };
    const auto start = std::chrono::steady_clock::now();
    Progress progress("cellsim render " + runner.sim().scene().name);
    emit();
    double next_frame = a.every_s;
    while (true) {
        // Run to the next frame time (or the end), measuring and checking health on the way.
        const RunTarget to_frame{a.until_s >= 0 ? std::min(next_frame, a.until_s) : next_frame, a.steady};
        while (runner.advance(to_frame)) {
        }
        if (!runner.healthy()) break;
        const RunTarget end{a.until_s, a.steady};
        if (to_frame.reached(runner.sim(), runner.protocol()) && runner.sim().world().time_s >= next_frame - 0.5 * runner.sim().world().dt_s) {
            emit();
            next_frame += a.every_s;
        }
        if (end.reached(runner.sim(), runner.protocol())) break;
        std::ostringstream d;
        d.precision(4);
        d << "t " << runner.sim().world().time_s * 1e6 << " us  " << frame << " frames";
        progress.update(a.until_s > 0 ? runner.sim().world().time_s / a.until_s : -1, d.str());
    }
    progress.finish();
    exporter.flush();
    folder.complete();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "%d frames (%dx%d, %s) in %.2f s wall: %.1f frames/s\n", frame, options.width_px,
                 options.height_px, a.field.c_str(), wall, frame / wall);
    std::printf("wrote %d frames %s/frame_*.png\nwrote %s\n", frame, a.out.c_str(), (out / "manifest.csv").c_str());
    if (vtk) std::printf("wrote %s\n", vtk->collection().path().c_str());
    if (!runner.healthy()) {
        std::fprintf(stderr, "cellsim render: stopped, %s\n", runner.failure().message.c_str());
        return 3;
    }
    return 0;
}

// Runs a scene's whole protocol; returns its final snapshot (throws with the diagnosis if it goes unstable).
Snapshot steadySnapshot(const std::string& scene_name) {
    Runner runner(loadScene(resolveScene(scene_name)));
    while (runner.advance(RunTarget{-1, true})) {
    }
    if (!runner.healthy()) throw RunUnstable(scene_name + ": " + runner.failure().message);
    return runner.snapshot();
}

struct FigureArgs {
    std::string out, size = "1024x1024", field = "pressure", fresh = "fresh_cell", dried = "drying_cell";
};

int figure3(const FigureArgs& a) {
    render::RenderOptions options;
    parseSize(a.size, options.width_px, options.height_px);
    options.field = fieldFromName(a.field);
    for (const std::string& name : {a.fresh, a.dried}) Simulation check{loadScene(resolveScene(name))};  // both valid before the runs
    OutputFolder folder(a.out, "figure3");
    const auto start = std::chrono::steady_clock::now();
    std::fprintf(stderr, "figure3: running %s and %s to steady state (two threads)...\n", a.fresh.c_str(), a.dried.c_str());
    Snapshot fresh, dried;
    std::string error;
    std::thread t([&] {
        try {
            dried = steadySnapshot(a.dried);
        } catch (const std::exception& e) {
            error = e.what();
        }
    });
    fresh = steadySnapshot(a.fresh);
    t.join();
    if (!error.empty()) throw RunUnstable(error);
    render::HeadlessRenderer renderer;
    const render::RenderOptions shared = render::sharedPanelOptions(fresh, dried, options);
    const fs::path out(a.out);
    render::writePngAtomic(out / "fresh.png", options.width_px, options.height_px, renderer.renderRGBA(fresh, shared));
    render::writePngAtomic(out / "dried.png", options.width_px, options.height_px, renderer.renderRGBA(dried, shared));
    const render::RgbaImage both = render::renderSideBySide(renderer, fresh, dried, options, "(a) fresh", "(b) dried");
    render::writePngAtomic(out / "figure3.png", both.width_px, both.height_px, both.rgba);
    std::fprintf(stderr, "figure3: fresh X/X0 %.3f, dried X/X0 %.3f, A/A0 %.3f; %.1f s wall\n", fresh.moisture_ratio,
                 dried.moisture_ratio, dried.area_ratio,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    folder.complete();
    for (const char* f : {"fresh.png", "dried.png", "figure3.png"}) std::printf("wrote %s\n", (out / f).c_str());
    return 0;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "run a scene headless and write PNG frames scheduled by simulated time");
    cmd->add_option("--scene", a->scene, "scene file or name")->required();
    auto* until = cmd->add_option("--until", a->until_s, "stop at this simulated time [s]")->check(positiveSeconds(kMaxSimulatedTime_s));
    auto* steady = cmd->add_flag("--steady", a->steady, "run the whole protocol");
    until->excludes(steady);
    cmd->add_option("--every", a->every_s, "simulated time between frames [s]")->capture_default_str()->check(positiveSeconds(kMaxSimulatedTime_s));
    cmd->add_option("--size", a->size, "frame size WIDTHxHEIGHT [px]")->capture_default_str();
    cmd->add_option("--field", a->field, "particle colour: pressure, density, speed, mass")->capture_default_str();
    cmd->add_option("--preset", a->preset, "accuracy preset: classroom, balanced or publication (docs/accuracy.md)");
    cmd->add_option("--param", a->params, "override a parameter: table.key=value (repeatable)");
    cmd->add_option("--vtk-every", a->vtk_every_s, "also write VTK files (ParaView) this often [s]")->check(positiveSeconds(kMaxSimulatedTime_s));
    cmd->add_option("--out", a->out, "output directory (frame_000000.png ..., manifest.csv)")->required();
    cmd->add_flag("--check", a->check_only, kCheckHelp);
    return [a]() -> int {
        return runCommand("render", [&] {
            if (a->until_s < 0 && !a->steady) throw InputError("give --until SECONDS or --steady");
            return renderScene(*a);
        });
    };
}

std::function<int()> addFigure3Command(CLI::App& app) {
    auto a = std::make_shared<FigureArgs>();
    CLI::App* cmd = app.add_subcommand("figure3", "the paper's figure 3: a fresh and a dried cell (X/X0 ~ 0.3), same scale");
    cmd->add_option("--out", a->out, "output directory (fresh.png, dried.png, figure3.png)")->required();
    cmd->add_option("--size", a->size, "panel size WIDTHxHEIGHT [px]")->capture_default_str();
    cmd->add_option("--field", a->field, "particle colour: pressure, density, speed, mass")->capture_default_str();
    cmd->add_option("--fresh", a->fresh, "scene of the fresh cell")->capture_default_str();
    cmd->add_option("--dried", a->dried, "scene whose final state is the dried cell")->capture_default_str();
    return [a]() -> int { return runCommand("figure3", [&] { return figure3(*a); }); };
}

}  // namespace cellsim::app
