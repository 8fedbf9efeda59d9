// cellsim compress: the compression study (docs/compression.md). Runs a scene whose stages press the cell
// between the rigid plates at several moisture levels and writes compression.csv (one row per measurement with
// the plates on the cell), stages.csv, compression.gp and compression.png (force against strain, one curve per
// level, drawn by gnuplot).
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/child_process.hpp"
#include "app/command_status.hpp"
#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/progress.hpp"
#include "app/scene_paths.hpp"
#include "engine/study/compression_study.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/output/run_outputs.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim::app {

namespace {

namespace fs = std::filesystem;

struct CompressArgs {
    std::string scene = "compression_study", out;
    std::vector<std::string> params;
};

// Force (mN) against strain (%), loading solid, release dashed in the same colour; one colour per level from
// dark blue (fresh) to light orange (driest).
std::string gnuplotScript(const CompressionStudy& s, double height_m) {
    // Okabe-Ito colours (distinguishable with colour-vision deficiencies), wet (blue) to dry (vermillion).
    static const char* colours[] = {"#0072b2", "#009e73", "#e69f00", "#d55e00", "#cc79a7", "#000000"};
    std::ostringstream g;
    g << "# Force against strain of the compression study from compression.csv; restyle freely.\n"
         "set terminal pngcairo size 1200,850 font 'DejaVu Sans,18' linewidth 2\n"
         "set output 'compression.png'\n"
         "set datafile separator ','\n"
         "set termoption noenhanced\n"
         "set title 'Cell pressed between rigid plates: force against strain'\n"
         "set xlabel 'compressive strain 1 − d / d_contact (%)   (d: gap between the wall mid-lines)'\n";
    g << "set ylabel 'plate force F (mN, slice height H = " << height_m * 1e6 << " µm)'\n";
    g << "set key top left box opaque font ',16' spacing 1.2 title 'moisture X/X0' width 1\n"
         "set grid lc rgb '#d0d0d0'\nset border lw 1.5\nset tics out nomirror\n"
         "set xrange [0:*]\nset yrange [0:*]\nset mxtics 2\nset mytics 2\n";
    g << "plot ";
    for (std::size_t i = 0; i < s.levels.size(); ++i) {
        const char* c = colours[std::min<std::size_t>(i, 5)];
        char x[32];
        std::snprintf(x, sizeof x, "%.2f", s.levels[i].x_over_x0);
        if (i) g << ", \\\n     ";
        g << "'compression.csv' using (column('level') == " << i << " && column('loading') == 1 ? 100*column('strain') : 1/0)"
          << ":(1e3*column('plate_force_N')) with lines lw 3 lc rgb '" << c << "' title '" << x << ", pressing'";
        g << ", \\\n     'compression.csv' using (column('level') == " << i
          << " && column('loading') == 0 && column('plate_force_N') > 0 ? 100*column('strain') : 1/0)"
          << ":(1e3*column('plate_force_N')) with lines lw 1.5 dt 2 lc rgb '" << c << "' title '" << x << ", opening'";
    }
    g << "\n";
    return g.str();
}

int compress(const CompressArgs& a) {
    Scene scene = loadScene(resolveScene(a.scene));
    for (const auto& p : a.params) applyOverride(scene, p);
    if (!scene.hasEffect("rigid_plates"))
        throw InputError(scene.path + ": key 'effects': the compression study needs \"rigid_plates\" in the list");
    const double height_m = scene.table("geometry").real("height_m");
    const fs::path out(a.out);
    { Simulation check{Scene(scene)}; }  // the input is valid before anything runs or is written
    OutputFolder folder(out, "compress");
    Progress progress("cellsim compress " + scene.name);
    const CompressionStudy study =
        runCompressionStudy(std::move(scene), [&](double f, const std::string& note) { progress.update(f, note); });
    progress.finish();
    writeFileAtomic((out / "compression.csv").string(), compressionCsv(study));
    writeFileAtomic((out / "stages.csv").string(), stagesCsv(study.stages, height_m));
    writeFileAtomic((out / "compression.gp").string(), gnuplotScript(study, height_m));
    std::printf("wrote %s\nwrote %s\nwrote %s\n", (out / "compression.csv").c_str(), (out / "stages.csv").c_str(),
                (out / "compression.gp").c_str());
    plotWithGnuplot("compress", out, "compression.gp", "compression.png");
    // Per level: the force at 10, 20, 30, 40 % strain while loading.
    std::printf("\n%-14s %7s %10s %10s %10s %10s %10s\n", "level", "X/X0", "d0_um", "F10%_mN", "F20%_mN", "F30%_mN",
                "F40%_mN");
    for (std::size_t i = 0; i < study.levels.size(); ++i) {
        double f[4] = {0, 0, 0, 0};
        for (const auto& r : study.rows)
            if (r.level == static_cast<int>(i) && r.loading)
                for (int k = 0; k < 4; ++k)
                    if (r.strain <= 0.1 * (k + 1)) f[k] = r.plate_force_N;
        std::printf("%-14.14s %7.3f %10.2f %10.4f %10.4f %10.4f %10.4f\n", study.levels[i].label.c_str(),
                    study.levels[i].x_over_x0, study.levels[i].contact_gap_m * 1e6, f[0] * 1e3, f[1] * 1e3, f[2] * 1e3,
                    f[3] * 1e3);
    }
    folder.complete();  // every output is whole, also when the study stopped early
    if (!study.healthy) {
        std::fprintf(stderr, "compress: stopped early: %s\n", study.failure.c_str());
        return 3;
    }
    return 0;
}

}  // namespace

std::function<int()> addCompressCommand(CLI::App& app) {
    auto a = std::make_shared<CompressArgs>();
    CLI::App* cmd = app.add_subcommand("compress", "the compression study: force against strain at several moisture levels");
    cmd->add_option("--scene", a->scene, "a scene with rigid_plates stages")->capture_default_str();
    cmd->add_option("--out", a->out, "output directory: compression.csv, stages.csv, compression.png")->required();
    cmd->add_option("--param", a->params, "table.key=value override (repeatable)");
    return [a]() -> int { return runCommand("compress", [&] { return compress(*a); }); };
}

}  // namespace cellsim::app
