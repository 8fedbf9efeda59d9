// cellsim sweep: every drying state of a scene to steady state, and the paper's figure 4 from them.
// A per-case scene ([[state]] tables, protocol P1) runs its states in parallel (--jobs); a continuous scene
// (protocol P2) is one run whose stages marked `state = true` are the states (the drying path matters: each
// level starts from the one before, as in an oven); with `steady_state.branch_holds` its states' holds run as
// branches off the drying path, on --jobs threads. The runs are engine/study/sweep_runner.hpp's: every state's
// run writes DIR/states/NN/stages.csv and a state file per stage end, and the figures are made from those
// files, so `--emit-jobs` (one `cellsim run` line per state, for GNU parallel or a Slurm array) and `--merge`
// give the same outputs as a local sweep. A tissue scene adds the per-cell study: each cell at each state against
// its own fresh state, means with SD bars over the cells (engine/study/tissue_sweep.hpp).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/child_process.hpp"
#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "app/output_folder.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/run/branched_sweep.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/study/sweep.hpp"
#include "engine/study/sweep_runner.hpp"
#include "engine/study/tissue_sweep.hpp"
#include "engine/core/cell_view.hpp"
#ifdef CELLSIM_HAVE_RENDER
#include "render/headless_renderer.hpp"
#include "render/image_compose.hpp"
#include "render/png_writer.hpp"
#include "render/side_by_side.hpp"
#endif

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

// In a sweep's folder: which scene file its states were run from (a rerun resumes only the same one).
constexpr const char* kSweepInputName = "sweep_input.txt";

struct SweepArgs {
    std::string scene, out, emit_jobs;
    std::vector<std::string> merge, references;
    int jobs = 2;
    bool check_only = false;
};

// The state runs' progress, a line each on stderr.
void progressLine(const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }

// What the states' results depend on: the scene file's bytes (a rerun resumes only the same input).
std::string sweepFingerprint(const Scene& scene) {
    std::ifstream in(scene.path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    char hash[24];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(fnv1a64(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())));
    return "scene " + scene.name + "\nfile " + fs::absolute(scene.path).string() + "\nfnv1a64 " + hash + "\n";
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The figure-4 scripts' common head: three panels side by side on the moisture axis.
void beginFigure4Script(std::ostream& g, const char* comment, const char* png, const char* x_label) {
    g << "# " << comment << "; restyle freely.\n"
      << "set terminal pngcairo size 1800,600 font 'DejaVu Sans,16' linewidth 2\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set termoption noenhanced\nset key bottom right font ',12' spacing 1.1\nset grid\nset xrange [0:1.05]\nset yrange [0:1.15]\n"
      << "set xlabel '" << x_label << "'\n"
      << "set multiplot layout 1,3\n";
}

// Each reference set's points of column `col` added to the panel's plot line (or, with feret_fallback, its
// Feret diameter when it has no `col`); rows whose moisture the source does not state are levels, drawn dashed.
void plotReferenceSets(std::ostream& g, const std::vector<ReferenceSet>& refs, const std::string& col,
                       bool feret_fallback) {
    for (const auto& r : refs) {
        const std::string rcol = (feret_fallback && r.table.column(col) < 0) ? "Dferet_over_D0" : col;
        const int cy = r.table.column(rcol), cx = r.table.column("X_over_X0");
        if (cy < 0) continue;
        const std::string name = r.name + (rcol != col ? " (Feret)" : "");
        g << ", \\\n     '" << r.name << ".csv' using 'X_over_X0':'" << rcol
          << "' with points pt 9 ps 2.2 lc rgb '#c0392b' title '" << name << "'";
        const std::string level_title = r.name.substr(0, 24) + ": end of drying, X not stated";
        for (const auto& row : r.table.rows)
            if (cx >= 0 && !std::isfinite(row[static_cast<std::size_t>(cx)]) && std::isfinite(row[static_cast<std::size_t>(cy)]))
                g << ", \\\n     " << row[static_cast<std::size_t>(cy)]
                  << " with lines dt 2 lc rgb '#c0392b' title '" << level_title << "'";
    }
}

std::string gnuplotScript(const std::vector<ReferenceSet>& refs) {
    std::ostringstream g;
    beginFigure4Script(g, "Figure 4 of the seed paper from figure4.csv (model) and the reference sets", "figure4.png",
                       "X/X0 (moisture content)");
    const char* panels[3][3] = {{"A_over_A0", "(a) cell area A/A0", "A/A0"},
                                {"Deq_over_D0", "(b) cell diameter D/D0 (equivalent; Feret grey)", "D/D0"},
                                {"P_over_P0", "(c) cell perimeter P/P0", "P/P0"}};
    for (int i = 0; i < 3; ++i) {
        const std::string col = panels[i][0];
        g << "set title '" << panels[i][1] << "'\nset ylabel '" << panels[i][2] << "'\n";
        g << "f" << i << "(x) = a" << i << "*x + b" << i << "\n";
        g << "fit f" << i << "(x) 'figure4.csv' using 'X_over_X0':'" << col << "' via a" << i << ", b" << i << "\n";
        g << "plot 'figure4.csv' using 'X_over_X0':'" << col << "' with points pt 7 ps 1.8 lc rgb '#1f4e9c' title 'model', \\\n"
          << "     f" << i << "(x) with lines lc rgb '#1f4e9c' title sprintf('fit %.2f X + %.2f', a" << i << ", b" << i << ")";
        if (i == 1) g << ", \\\n     'figure4.csv' using 'X_over_X0':'Dferet_over_D0' with points pt 5 ps 1.4 lc rgb '#7f7f7f' title 'model, Feret'";
        plotReferenceSets(g, refs, col, i == 1);
        g << "\n";
    }
    g << "unset multiplot\n";
    return g.str();
}

// The tissue's figure 4: per-cell means with SD bars (x and y) against X/X0, and the reference sets.
std::string tissueGnuplotScript(const std::vector<ReferenceSet>& refs) {
    std::ostringstream g;
    beginFigure4Script(g, "Figure 4 for a tissue from figure4_cells.csv: per-cell means, bars one SD over the cells",
                       "figure4_cells.png", "X/X0 (moisture content, mean over the cells)");
    const char* panels[3][3] = {{"A_over_A0", "(a) cell area A/A0, per cell", "A/A0"},
                                {"Dferet_over_D0", "(b) Feret diameter D_F/D_F0, per cell", "D/D0"},
                                {"P_over_P0", "(c) cell perimeter P/P0, per cell", "P/P0"}};
    for (int i = 0; i < 3; ++i) {
        const std::string col = panels[i][0];
        g << "set title '" << panels[i][1] << "'\nset ylabel '" << panels[i][2] << "'\n";
        g << "plot 'figure4_cells.csv' using 'X_over_X0_mean':'" << col << "_mean':'X_over_X0_sd':'" << col
          << "_sd' with xyerrorbars pt 7 ps 1.6 lc rgb '#1f4e9c' title 'tissue: mean +- SD over the cells'";
        plotReferenceSets(g, refs, col, false);
        g << "\n";
    }
    g << "unset multiplot\n";
    return g.str();
}

// For a tissue scene: each cell measured at every state (from the states' saved stage ends), normalised by
// its own fresh state; figure4_cells.csv, .gp, .png and a summary on stdout. Nothing for a single cell.
void tissueCellStudy(const std::vector<Scene>& scenes, const std::vector<std::string>& dirs, const fs::path& out,
                     const std::vector<ReferenceSet>& refs) {
    if (dirs.size() != scenes.size()) return;
    std::vector<Measurements> fresh;
    std::vector<std::vector<Measurements>> states;
    std::vector<std::vector<ShapeMetrics>> shapes;
    std::vector<std::string> labels;
    for (std::size_t j = 0; j < scenes.size(); ++j) {
        const CsvTable t = readCsv(dirs[j] + "/stages.csv");
        const int cs = t.column("sweep_state"), cf = t.column("fresh_reference"), cl = t.column("label");
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            const bool is_state = cs >= 0 && t.rows[r][static_cast<std::size_t>(cs)] == 1;
            const bool is_fresh = cf >= 0 && t.rows[r][static_cast<std::size_t>(cf)] == 1;
            if (!is_state && !is_fresh) continue;
            char name[48];
            std::snprintf(name, sizeof name, "/stage_%02zu.state", (r + 1) % 100000);
            Runner runner{Scene(scenes[j])};
            runner.load(dirs[j] + name);
            const World& world = runner.sim().world();
            if (!isTissue(world)) return;
            std::vector<Measurements> cells = measureCells(world);
            if (is_fresh && fresh.empty()) fresh = cells;
            if (is_state) {
                std::vector<ShapeMetrics> cell_shapes;
                for (std::size_t c = 0; c < cells.size(); ++c)
                    cell_shapes.push_back(measureShape(cellWorld(world, c), world.contact_r0_m));
                shapes.push_back(std::move(cell_shapes));
                states.push_back(std::move(cells));
                labels.push_back(cl >= 0 ? t.text[r][static_cast<std::size_t>(cl)] : "");
            }
        }
    }
    if (fresh.empty() || states.empty()) return;
    const std::vector<TissueSweepRow> rows = tissueSweepRows(fresh, states, shapes, labels);
    writeFileAtomic((out / "figure4_cells.csv").string(), tissueFigure4Csv(rows));
    writeFileAtomic((out / "figure4_cells.gp").string(), tissueGnuplotScript(refs));
    std::printf("wrote %s\nwrote %s\n", (out / "figure4_cells.csv").c_str(), (out / "figure4_cells.gp").c_str());
    plotWithGnuplot("sweep", out, "figure4_cells.gp", "figure4_cells.png");
    std::printf("\nper cell (%zu cells), mean +- SD over the cells; soundness of the worst cell (MODEL §4.4):\n"
                "%-34s %13s %13s %13s %13s %13s %13s %6s %5s %6s %7s\n",
                fresh.size(), "state", "X/X0", "A/A0", "Fer/D0", "P/P0", "round/fresh", "elong/fresh", "void", "lobe",
                "pieces", "balance");
    for (const auto& r : rows) {
        std::printf("%-34.34s", r.label.c_str());
        for (const char* q : {"X_over_X0", "A_over_A0", "Dferet_over_D0", "P_over_P0", "roundness_over_fresh",
                              "elongation_over_fresh"})
            std::printf("  %5.3f+-%5.3f", r.get(q).mean, r.get(q).sd);
        const CellSpread& balance = r.get("area_balance");
        std::printf(" %6.3f %5.0f %6.0f %7.3f\n", r.get("void_fraction").max, r.get("min_lobe_particles").min,
                    r.get("fluid_pieces").max,
                    std::abs(balance.min - 1) > std::abs(balance.max - 1) ? balance.min : balance.max);
    }
}

#ifdef CELLSIM_HAVE_RENDER
// The cell at each state, same scale, four panels a row.
void statesPicture(const std::vector<Scene>& scenes, const std::vector<std::string>& dirs, const fs::path& out,
                   const std::vector<SweepRow>& rows) {
    if (dirs.size() != scenes.size()) return;
    std::vector<Snapshot> shots;
    for (std::size_t j = 0; j < scenes.size(); ++j) {
        const CsvTable t = readCsv(dirs[j] + "/stages.csv");
        const int cs = t.column("sweep_state");
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            if (t.rows[r][static_cast<std::size_t>(cs)] != 1) continue;
            char name[48];
            std::snprintf(name, sizeof name, "/stage_%02zu.state", (r + 1) % 100000);
            Runner runner{Scene(scenes[j])};
            runner.load(dirs[j] + name);
            Snapshot s = runner.snapshot();
            s.scene_name = rows.size() > shots.size() ? rows[shots.size()].label : s.scene_name;
            shots.push_back(std::move(s));
        }
    }
    if (shots.empty()) return;
    render::HeadlessRenderer renderer;
    render::RenderOptions options;
    options.width_px = options.height_px = 480;
    options.show_colour_bar = false;
    options = render::sharedPanelOptions(shots.front(), shots.front(), options);  // the fresh cell's extent
    const int per_row = 4, gap = 6;
    const int rows_n = static_cast<int>((shots.size() + per_row - 1) / per_row);
    render::RgbaImage grid;
    grid.width_px = per_row * options.width_px + (per_row - 1) * gap;
    grid.height_px = rows_n * options.height_px + (rows_n - 1) * gap;
    grid.rgba.assign(static_cast<std::size_t>(grid.width_px) * grid.height_px * 4, 150);
    for (std::size_t i = 0; i < shots.size(); ++i) {
        const std::vector<std::uint8_t> img = renderer.renderRGBA(shots[i], options);
        const int ox = static_cast<int>(i % per_row) * (options.width_px + gap);
        const int oy = static_cast<int>(i / per_row) * (options.height_px + gap);
        for (int y = 0; y < options.height_px; ++y)
            std::copy_n(img.begin() + static_cast<std::ptrdiff_t>(y) * options.width_px * 4, options.width_px * 4,
                        grid.rgba.begin() + (static_cast<std::ptrdiff_t>(oy + y) * grid.width_px + ox) * 4);
    }
    render::writePngAtomic(out / "states.png", grid.width_px, grid.height_px, grid.rgba);
    std::printf("wrote %s\n", (out / "states.png").c_str());
}
#endif

int merge(const Scene* scene, const std::vector<std::string>& dirs, const fs::path& out, const SweepArgs& a,
          double wall_s) {
    std::vector<CsvTable> tables;
    for (const auto& d : dirs) tables.push_back(readCsv(d + "/stages.csv"));
    const std::vector<SweepRow> rows = sweepRows(tables);
    std::vector<ReferenceSet> refs;
    std::vector<std::string> ref_files = a.references;
    const fs::path builtin = referenceDirectory();
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(builtin, ec))
        if (e.path().extension() == ".csv") ref_files.push_back(e.path().string());
    for (const auto& f : ref_files) {
        ReferenceSet r{fs::path(f).stem().string(), readCsv(f)};
        fs::copy_file(f, out / (r.name + ".csv"), fs::copy_options::overwrite_existing, ec);
        refs.push_back(std::move(r));
    }
    writeFileAtomic((out / "figure4.csv").string(), figure4Csv(rows));
    writeFileAtomic((out / "fits.csv").string(), fitsCsv(rows, refs));
    writeFileAtomic((out / "figure4.gp").string(), gnuplotScript(refs));
    std::printf("wrote %s\nwrote %s\nwrote %s\n", (out / "figure4.csv").c_str(), (out / "fits.csv").c_str(),
                (out / "figure4.gp").c_str());
    plotWithGnuplot("sweep", out, "figure4.gp", "figure4.png");
    if (scene) tissueCellStudy(sweepStateScenes(*scene), dirs, out, refs);
#ifdef CELLSIM_HAVE_RENDER
    if (scene) statesPicture(sweepStateScenes(*scene), dirs, out, rows);
#else
    (void)scene;
#endif
    // Summary on stdout.
    std::printf("\n%-34s %7s %7s %7s %7s %7s %6s %5s %6s\n", "state", "X/X0", "A/A0", "Deq/D0", "Fer/D0", "P/P0",
                "void", "lobe", "turgor");
    for (const auto& r : rows)
        std::printf("%-34.34s %7.3f %7.3f %7.3f %7.3f %7.3f %6.3f %5.0f %6.1f\n", r.label.c_str(), r.get("X_over_X0"),
                    r.get("A_over_A0"), r.get("Deq_over_D0"), r.get("Dferet_over_D0"), r.get("P_over_P0"),
                    r.get("void_fraction"), r.get("min_lobe_particles"), r.get("turgor_Pa") / 1e3);
    std::vector<double> x, y;
    for (const auto& r : rows) {
        x.push_back(r.get("X_over_X0"));
        y.push_back(r.get("A_over_A0"));
    }
    const LineFit f = fitLine(x, y);
    std::printf("A/A0 = %.3f X/X0 + %.3f (R2 %.4f); %zu states", f.slope, f.intercept, f.r2, rows.size());
    if (wall_s > 0) std::printf(" in %.1f s wall", wall_s);
    std::printf("\n");
    return 0;
}

// The reference sets, read (and so checked) before any state runs.
void checkReferences(const std::vector<std::string>& files) {
    for (const auto& f : files) {
        requireInputFile(f, "--reference");
        const CsvTable t = readCsv(f);
        if (t.column("X_over_X0") < 0)
            throw InputError("--reference " + f + ": no column X_over_X0 (expected the columns of assets/reference/*.csv)");
        for (const std::string& name : sweepColumns())  // the columns the figures and fits read are numbers
            if (const int c = t.column(name); c >= 0) t.requireNumbers(c);
    }
}

int sweep(const SweepArgs& a) {
    const fs::path out(a.out);
    checkReferences(a.references);
    if (!a.merge.empty()) {
        std::unique_ptr<Scene> scene;
        if (!a.scene.empty()) scene = std::make_unique<Scene>(loadScene(resolveScene(a.scene)));
        std::vector<std::string> dirs;
        for (const auto& m : a.merge) {
            if (fs::exists(fs::path(m) / "stages.csv")) dirs.push_back(m);
            std::error_code ec;
            for (const auto& e : fs::directory_iterator(fs::path(m) / "states", ec))
                if (fs::exists(e.path() / "stages.csv")) dirs.push_back(e.path().string());
        }
        std::sort(dirs.begin(), dirs.end());
        if (dirs.empty()) throw InputError("--merge: no stages.csv found in the given directories");
        if (a.check_only) return checkedOnly("sweep");
        OutputFolder folder(out, "sweep --merge");
        const int status = merge(scene.get(), dirs, out, a, 0);
        folder.complete();
        return status;
    }
    if (a.scene.empty()) throw InputError("--scene FILE is required (except with --merge)");
    const Scene scene = loadScene(resolveScene(a.scene));
    std::vector<Scene> scenes = sweepStateScenes(scene);
    bool any_state = false;
    for (const auto& s : scenes)
        for (const auto& st : s.stages) any_state = any_state || st.sweep_state;
    if (!any_state)
        throw InputError(scene.path + ": no drying states to sweep: the scene has no [[state]] tables and no stage "
                         "with state = true (`cellsim scenes` lists the drying scenes)");
    // States (or branched holds) run in parallel on --jobs threads: one thread inside each step, or they
    // oversubscribe.
    if (a.jobs > 1 && (scenes.size() > 1 || branchesHolds(scene)))
        for (auto& s : scenes) applyOverride(s, "numerics.threads=1");
    for (const auto& s : scenes) Simulation check{Scene(s)};  // every state's input is valid before any runs
    if (!a.emit_jobs.empty()) requireOutputFilePath(a.emit_jobs, "--emit-jobs");
    if (a.check_only) return checkedOnly("sweep");
    if (!a.emit_jobs.empty()) {
        std::ostringstream o;
        for (std::size_t j = 0; j < scenes.size(); ++j)
            o << "cellsim sweep-state --scene " << fs::absolute(scene.path).string() << " --state " << j << " --out "
              << fs::absolute(sweepStateDir(out, j)).string() << "\n";
        writeFileAtomic(a.emit_jobs, o.str());
        std::printf("wrote %s (%zu jobs); then: cellsim sweep --scene %s --merge %s --out %s\n", a.emit_jobs.c_str(),
                    scenes.size(), a.scene.c_str(), a.out.c_str(), a.out.c_str());
        return 0;
    }
    // An interrupted sweep of the same scene file (its PARTIAL marker and input record are still there) is
    // resumed: the states whose stages.csv was written are kept. Anything else starts over.
    const std::string fingerprint = sweepFingerprint(scene);
    std::error_code ec;
    const bool resumable = fs::exists(out / OutputFolder::kPartialName, ec) &&
                           readText(out / kSweepInputName) == fingerprint;
    OutputFolder folder(out, "sweep");
    std::vector<bool> done(scenes.size(), false);
    std::size_t kept = 0;
    if (resumable)
        for (std::size_t j = 0; j < scenes.size(); ++j)
            if (fs::exists(fs::path(sweepStateDir(out, j)) / "stages.csv", ec)) done[j] = true, ++kept;
    if (kept > 0) {
        std::fprintf(stderr, "sweep %s: resuming an interrupted sweep: %zu of %zu state run(s) finished earlier are kept\n",
                     scene.name.c_str(), kept, scenes.size());
    } else {
        if (fs::exists(out / "states", ec))
            std::fprintf(stderr, "sweep %s: starting over in %s (%s)\n", scene.name.c_str(), a.out.c_str(),
                         resumable ? "no state run of the interrupted sweep had finished"
                                   : "the earlier sweep there finished, or was of another scene file");
        folder.clear({"states", "figure4.csv", "fits.csv", "figure4.gp", "figure4.png", "states.png", "gnuplot.log",
                      "figure4_cells.csv", "figure4_cells.gp", "figure4_cells.png"});
    }
    writeFileAtomic((out / kSweepInputName).string(), fingerprint);
    const auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "sweep %s: %zu run(s) on %d job(s)\n", scene.name.c_str(), scenes.size() - kept, a.jobs);
    runSweepStates(scenes, done, out, a.jobs, progressLine);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<std::string> dirs;
    for (std::size_t j = 0; j < scenes.size(); ++j) dirs.push_back(sweepStateDir(out, j));
    const int status = merge(&scene, dirs, out, a, wall);
    folder.complete();
    return status;
}

}  // namespace

std::function<int()> addSweepCommand(CLI::App& app) {
    auto a = std::make_shared<SweepArgs>();
    CLI::App* cmd = app.add_subcommand("sweep", "every drying state of a scene to steady state; figure 4 (A, D, P vs X)");
    cmd->add_option("--scene", a->scene, "a drying scene (water_potential_drying, contraction_drying, seed_states, tissue_dried)");
    cmd->add_option("--out", a->out, "output directory: figure4.csv, fits.csv, figure4.png, states.png (a tissue also figure4_cells.*)")->required();
    cmd->add_option("--jobs", a->jobs, "threads for the states (per-case scenes) or the branched holds (continuous scenes)")->capture_default_str()->check(CLI::Range(1, 64));
    cmd->add_option("--reference", a->references, "a CSV of your own measurements (columns as assets/reference)");
    cmd->add_option("--emit-jobs", a->emit_jobs, "write one `cellsim sweep-state` line per state here, run nothing");
    cmd->add_option("--merge", a->merge, "build the outputs from finished state runs (directories)")->expected(1, -1);
    cmd->add_flag("--check", a->check_only, kCheckHelp);
    return [a]() -> int { return runCommand("sweep", [&] { return sweep(*a); }); };
}

std::function<int()> addSweepStateCommand(CLI::App& app) {
    auto a = std::make_shared<std::pair<SweepArgs, std::size_t>>();
    CLI::App* cmd = app.add_subcommand("sweep-state", "run one state of a sweep (what --emit-jobs lines call)");
    cmd->add_option("--scene", a->first.scene, "the sweep's scene")->required();
    cmd->add_option("--state", a->second, "state index (0 ...)")->required();
    cmd->add_option("--out", a->first.out, "this state's directory")->required();
    return [a]() -> int {
        return runCommand("sweep-state", [&] {
            const Scene scene = loadScene(resolveScene(a->first.scene));
            const std::vector<Scene> scenes = sweepStateScenes(scene);
            if (a->second >= scenes.size())
                throw InputError("--state " + std::to_string(a->second) + ": the scene has " +
                                 std::to_string(scenes.size()) + " state run(s)");
            Simulation check{Scene(scenes[a->second])};
            OutputFolder folder(a->first.out, "sweep-state");
            folder.clear({"stages.csv", "last_good.state"});
            folder.clearMatching("stage_", {".state"});
            runSweepState(scenes[a->second], a->first.out, 1, progressLine);
            folder.complete();
            std::printf("wrote %s/stages.csv\n", a->first.out.c_str());
            return 0;
        });
    };
}

}  // namespace cellsim::app
