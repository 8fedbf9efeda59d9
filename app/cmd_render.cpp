// cellsim render: a scene run headless with PNG frames scheduled by simulated time and a manifest;
// cellsim figure3: the paper's figure 3, a fresh and a strongly dried cell (or tissue) side by side at the same
// scale: the fresh reference and the end of one scene's protocol (--scene), or the end states of two scenes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/frame_export.hpp"
#include "app/frame_manifest.hpp"
#include "app/fresh_end_figure.hpp"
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
#include "render/view_transform.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

// The frame names have six digits.
constexpr double kMaxFrames = 1e6;

struct RenderArgs {
    std::string scene, out, size = "1024x1024", field = "pressure", preset, video;
    std::vector<std::string> compare;  // two scene specs: NAME[:table.key=value,...]
    double until_s = -1, every_s = 1e-6, vtk_every_s = 0, text_scale = 1.0;
    int fps = 25;
    bool steady = false, check_only = false;
    std::vector<std::string> params;
};

// "fresh_cell:osmotic_transport.permeability_m_Pa_s=1e-6,osmotic_transport.osmotic_potential_Pa=-2e5": the scene
// and its overrides (a compare panel); the label is the text after the colon, or the scene name.
struct SceneSpec {
    std::string scene, label;
    std::vector<std::string> overrides;
};

SceneSpec parseSceneSpec(const std::string& text) {
    SceneSpec s;
    const auto colon = text.find(':');
    s.scene = text.substr(0, colon);
    if (colon != std::string::npos) {
        std::stringstream rest(text.substr(colon + 1));
        std::string item;
        while (std::getline(rest, item, ','))
            if (!item.empty()) s.overrides.push_back(item);
        s.label = text.substr(colon + 1);
    }
    if (s.scene.empty()) throw InputError("--compare " + text + ": expected SCENE or SCENE:table.key=value,...");
    return s;
}

Scene sceneFor(const std::string& name, const std::vector<std::string>& overrides, const RenderArgs& a) {
    Scene scene = loadScene(resolveScene(name));
    if (!a.preset.empty()) applyPreset(scene, a.preset);
    for (const auto& p : a.params) applyOverride(scene, p);
    for (const auto& p : overrides) applyOverride(scene, p);
    return scene;
}

// Short panel label: the overrides without their table names ("permeability_m_Pa_s=1e-6"), or the scene name.
std::string panelLabel(const SceneSpec& s, const Scene& scene) {
    if (s.overrides.empty()) return scene.name;
    std::string label;
    for (const std::string& o : s.overrides) label += (label.empty() ? "" : ", ") + o.substr(o.find('.') + 1);
    return label;
}

int renderScene(const RenderArgs& a) {
    const bool compare = !a.compare.empty();
    std::vector<SceneSpec> specs;
    if (compare) {
        if (a.compare.size() != 2) throw InputError("--compare: expected two scenes, A B");
        specs = {parseSceneSpec(a.compare[0]), parseSceneSpec(a.compare[1])};
    } else {
        specs = {SceneSpec{a.scene, "", {}}};
    }
    std::vector<std::unique_ptr<Runner>> runners;
    std::vector<std::string> labels;
    for (const SceneSpec& spec : specs) {
        Scene scene = sceneFor(spec.scene, spec.overrides, a);
        if (!scene.preset.empty())
            std::fprintf(stderr, "preset %s: %s\n", scene.preset.c_str(), presetExpectation(requirePreset(scene.preset)).c_str());
        labels.push_back(panelLabel(spec, scene));
        runners.push_back(std::make_unique<Runner>(std::move(scene)));
    }
    render::RenderOptions options;
    parseSize(a.size, options.width_px, options.height_px);
    options.field = fieldFromName(a.field);
    options.text_scale = static_cast<float>(a.text_scale);
    const bool pngs = !a.out.empty();
    if (!pngs && a.video.empty()) throw InputError("give --out DIR (PNG frames) or --video FILE.mp4, or both");
    if (!a.video.empty() && fs::path(a.video).extension() != ".mp4")
        throw InputError("--video " + a.video + ": expected a file name ending in .mp4 (H.264 in MP4)");
    for (const auto& r : runners) {
        const double dt_s = r->sim().world().dt_s;
        requireAtLeastOneStep(a.every_s, dt_s, "--every");
        requireAtLeastOneStep(a.vtk_every_s, dt_s, "--vtk-every");
    }
    if (a.until_s > 0 && a.until_s / a.every_s > kMaxFrames) {
        std::ostringstream o;
        o.precision(4);
        o << "--until " << a.until_s << " s with --every " << a.every_s << " s would write " << a.until_s / a.every_s
          << " frames, more than " << kMaxFrames << "; expected a larger --every";
        throw InputError(o.str());
    }

    if (a.check_only) return checkedOnly("render");
    // PNG frames: the folder is locked and marked PARTIAL until the last frame is whole; a video-only run has
    // no folder (the video itself is written to a temporary name and renamed when complete).
    std::unique_ptr<OutputFolder> folder;
    if (pngs) {
        folder = std::make_unique<OutputFolder>(a.out, "render");
        const std::size_t old = folder->clearMatching("frame_", {".png"}) + folder->clear({"manifest.csv"}) +
                                folder->clearMatching("cellsim", {".pvd", ".vtp"});
        if (old > 0)
            std::fprintf(stderr, "cellsim render: removed %zu files of an earlier render in %s\n", old, a.out.c_str());
    }
    const fs::path out(a.out);
    if (!a.video.empty()) {
        const fs::path parent = fs::absolute(a.video).parent_path();
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec || !fs::is_directory(parent)) throw InputError("--video " + a.video + ": cannot create its folder");
    }
    // A video (and a comparison) keeps one scale for every frame, so the class sees the cell change size:
    // the largest fit of the first frames, with room for the fresh cell's inflation (hoop strain ~1 %).
    if (!a.video.empty() || compare) {
        double half = 0;
        for (const auto& r : runners) {
            const Snapshot s = r->snapshot();
            half = std::max(half, render::fitHalfExtent_m(s, render::wallCentroid(s)));
        }
        options.half_extent_m = 1.05 * half;
    }

    // Declared before the exporter, whose writer thread adds each frame's line once its PNG is whole.
    std::unique_ptr<FrameManifest> manifest;
    if (pngs) manifest = std::make_unique<FrameManifest>((out / "manifest.csv").string(), compare);
    FrameExporter exporter(options, 4, a.video, a.fps);
    std::unique_ptr<VtkSeries> vtk;
    if (a.vtk_every_s > 0 && pngs && !compare) vtk = std::make_unique<VtkSeries>(a.out, "cellsim");
    int frame = 0;
    double next_vtk = 0;
    auto emit = [&]() {
        const Snapshot s = runners[0]->snapshot();
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06d.png", frame++);
        if (compare) {
            const Snapshot b = runners[1]->snapshot();
            if (pngs)
                exporter.enqueuePair(s, b, "(a) " + labels[0], "(b) " + labels[1], out / name,
                                     [m = manifest.get(), line = FrameManifest::pairLine(name, s, b)] { m->add(line); });
            else
                exporter.enqueuePair(s, b, "(a) " + labels[0], "(b) " + labels[1], fs::path());
        } else {
            if (pngs)
                exporter.enqueue(s, out / name, [m = manifest.get(), line = FrameManifest::line(name, s)] { m->add(line); });
            else
                exporter.enqueue(s, fs::path());
        }
        if (vtk && s.time_s >= next_vtk * (1 - 1e-9)) {
            vtk->write(s);
            next_vtk += a.vtk_every_s;
        }
    };
    const auto start = std::chrono::steady_clock::now();
    Progress progress("cellsim render " + (compare ? labels[0] + " | " + labels[1] : runners[0]->sim().scene().name));
    emit();
    double next_frame = a.every_s;
    const auto healthy = [&] {
        for (const auto& r : runners)
            if (!r->healthy()) return false;
        return true;
    };
    const auto ended = [&] {
        const RunTarget end{a.until_s, a.steady};
        for (const auto& r : runners)
            if (!end.reached(r->sim(), r->protocol())) return false;
        return true;
    };
    while (true) {
        // Each run to the next frame time (or the end), measuring and checking health on the way; in compare
        // mode both reach the same simulated time before the frame is drawn.
        const RunTarget to_frame{a.until_s >= 0 ? std::min(next_frame, a.until_s) : next_frame, a.steady};
        for (auto& r : runners)
            while (r->advance(to_frame)) {
            }
        if (!healthy()) break;
        bool at_frame = true;
        for (const auto& r : runners)
            at_frame = at_frame && to_frame.reached(r->sim(), r->protocol()) &&
                       r->sim().world().time_s >= next_frame - 0.5 * r->sim().world().dt_s;
        if (at_frame) {
            emit();
            next_frame += a.every_s;
        }
        if (ended()) break;
        const double t = runners[0]->sim().world().time_s;
        std::ostringstream d;
        d.precision(4);
        d << "t " << t * 1e6 << " us  " << frame << " frames, " << exporter.framesDone() << " written";
        if (!a.video.empty()) d << " to " << a.video;
        progress.update(a.until_s > 0 ? t / a.until_s : -1, d.str());
    }
    progress.finish();
    exporter.finish();
    if (folder) folder->complete();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "%d frames (%dx%d%s, %s) in %.2f s wall: %.1f frames/s\n", frame, options.width_px,
                 options.height_px, compare ? " per panel" : "", a.field.c_str(), wall, frame / wall);
    if (pngs) std::printf("wrote %d frames %s/frame_*.png\nwrote %s\n", frame, a.out.c_str(), (out / "manifest.csv").c_str());
    if (!a.video.empty())
        std::printf("wrote %s (%d frames, %s, %d frames/s: %.2f s)\n", a.video.c_str(), frame,
                    exporter.videoCodec().c_str(), a.fps, frame / static_cast<double>(a.fps));
    if (vtk) std::printf("wrote %s\n", vtk->collection().path().c_str());
    for (std::size_t i = 0; i < runners.size(); ++i)
        if (!runners[i]->healthy()) {
            std::fprintf(stderr, "cellsim render: stopped, %s%s\n", compare ? (labels[i] + ": ").c_str() : "",
                         runners[i]->failure().message.c_str());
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
    std::string out, size = "1024x1024", field = "pressure", fresh = "fresh_cell", dried = "drying_cell", scene;
    std::vector<std::string> params;  // overrides of --scene
};

// The --scene scene with its overrides; it must set a fresh reference, the left panel.
Scene figureScene(const FigureArgs& a) {
    Scene scene = loadScene(resolveScene(a.scene));
    for (const auto& p : a.params) applyOverride(scene, p);
    bool fresh = false;
    for (const auto& st : scene.stages) fresh = fresh || st.fresh_reference;
    if (!fresh)
        throw InputError(scene.path + ": no [[stage]] sets fresh_reference = true, so figure3 --scene has no fresh "
                         "state to show (give --fresh and --dried for two scenes' end states)");
    return scene;
}

// One run of `scene_name` through its protocol: the snapshot at its fresh reference and its end snapshot.
std::pair<Snapshot, Snapshot> freshAndEnd(Scene scene) {
    const std::string scene_name = scene.name;
    Runner runner(std::move(scene));
    FreshCapture fresh;
    Progress progress("figure3 " + runner.sim().scene().name);
    const std::size_t n = runner.sim().scene().stages.size();
    while (runner.advance(RunTarget{-1, true})) {
        fresh.observe(runner);
        progress.update(static_cast<double>(runner.protocol().stageIndex()) / static_cast<double>(n),
                        "stage " + std::to_string(std::min(runner.protocol().stageIndex() + 1, n)) + "/" +
                            std::to_string(n));
    }
    progress.finish();
    if (!runner.healthy()) throw RunUnstable(scene_name + ": " + runner.failure().message);
    fresh.observe(runner);
    if (!fresh.have) throw RunUnstable(scene_name + ": the protocol ended without its fresh reference state");
    return {fresh.snapshot, runner.snapshot()};
}

int figure3(const FigureArgs& a) {
    render::RenderOptions options;
    parseSize(a.size, options.width_px, options.height_px);
    options.field = fieldFromName(a.field);
    if (a.scene.empty() && !a.params.empty()) throw InputError("--param applies to --scene only");
    if (a.scene.empty())
        for (const std::string& name : {a.fresh, a.dried}) Simulation check{loadScene(resolveScene(name))};  // valid before the runs
    else
        Simulation check{figureScene(a)};
    OutputFolder folder(a.out, "figure3");
    const auto start = std::chrono::steady_clock::now();
    Snapshot fresh, dried;
    if (!a.scene.empty()) {
        std::fprintf(stderr, "figure3: running %s through its protocol...\n", a.scene.c_str());
        std::tie(fresh, dried) = freshAndEnd(figureScene(a));
    } else {
        std::fprintf(stderr, "figure3: running %s and %s to steady state (two threads)...\n", a.fresh.c_str(),
                     a.dried.c_str());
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
    }
    const auto written = writeFreshEndFigure(fs::path(a.out), fresh, dried, options, true);
    std::fprintf(stderr, "figure3: fresh X/X0 %.3f, dried X/X0 %.3f, A/A0 %.3f; %.1f s wall\n", fresh.moisture_ratio,
                 dried.moisture_ratio, dried.area_ratio,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    folder.complete();
    for (const auto& f : written) std::printf("wrote %s\n", f.c_str());
    return 0;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "run a scene headless and write PNG frames scheduled by simulated time");
    auto* scene = cmd->add_option("--scene", a->scene, "scene file or name");
    auto* compare = cmd->add_option("--compare", a->compare,
                                    "two runs side by side at one scale and one simulated time: A B, each SCENE or "
                                    "SCENE:table.key=value,... (e.g. fresh_cell:osmotic_transport.permeability_m_Pa_s=1e-6)")
                        ->expected(2);
    scene->excludes(compare);
    auto* until = cmd->add_option("--until", a->until_s, "stop at this simulated time [s]")->check(positiveSeconds(kMaxSimulatedTime_s));
    auto* steady = cmd->add_flag("--steady", a->steady, "run the whole protocol");
    until->excludes(steady);
    cmd->add_option("--every", a->every_s, "simulated time between frames [s]")->capture_default_str()->check(positiveSeconds(kMaxSimulatedTime_s));
    cmd->add_option("--size", a->size, "frame size WIDTHxHEIGHT [px]")->capture_default_str();
    cmd->add_option("--field", a->field, "particle colour: pressure, density, speed, mass")->capture_default_str();
    cmd->add_option("--preset", a->preset, "accuracy preset: classroom, balanced or publication (docs/accuracy.md)");
    cmd->add_option("--param", a->params, "override a parameter: table.key=value (repeatable)");
    cmd->add_option("--text-scale", a->text_scale,
                    "every text in the picture times this, for a projector (1: 1/30 of the frame height; the "
                    "window's large-font mode is 1.44)")
        ->capture_default_str()
        ->check(CLI::Range(0.25, 4.0));
    cmd->add_option("--vtk-every", a->vtk_every_s, "also write VTK files (ParaView) this often [s]")->check(positiveSeconds(kMaxSimulatedTime_s));
    cmd->add_option("--out", a->out, "output directory (frame_000000.png ..., manifest.csv)");
    cmd->add_option("--video", a->video, "also (or instead of --out) write the frames as an H.264 MP4 video");
    cmd->add_option("--fps", a->fps, "video playback rate [frames/s]")->capture_default_str()->check(CLI::Range(1, 120));
    cmd->add_flag("--check", a->check_only, kCheckHelp);
    return [a]() -> int {
        return runCommand("render", [&] {
            if (a->until_s < 0 && !a->steady) throw InputError("give --until SECONDS or --steady");
            if (a->scene.empty() && a->compare.empty()) throw InputError("give --scene NAME, or --compare A B");
            return renderScene(*a);
        });
    };
}

std::function<int()> addFigure3Command(CLI::App& app) {
    auto a = std::make_shared<FigureArgs>();
    CLI::App* cmd = app.add_subcommand(
        "figure3", "the paper's figure 3: a fresh and a dried cell or tissue, same scale (one --scene, or --fresh and --dried)");
    cmd->add_option("--out", a->out, "output directory (fresh.png, dried.png, figure3.png)")->required();
    cmd->add_option("--size", a->size, "panel size WIDTHxHEIGHT [px]")->capture_default_str();
    cmd->add_option("--field", a->field, "particle colour: pressure, density, speed, mass")->capture_default_str();
    auto* scene = cmd->add_option("--scene", a->scene,
                                  "one run of this scene: its fresh reference state beside its end state (e.g. tissue_dried)");
    auto* fresh = cmd->add_option("--fresh", a->fresh, "scene of the fresh cell")->capture_default_str();
    auto* dried = cmd->add_option("--dried", a->dried, "scene whose final state is the dried cell")->capture_default_str();
    scene->excludes(fresh);
    scene->excludes(dried);
    cmd->add_option("--param", a->params, "override a parameter of --scene: table.key=value (repeatable)");
    return [a]() -> int { return runCommand("figure3", [&] { return figure3(*a); }); };
}

}  // namespace cellsim::app
