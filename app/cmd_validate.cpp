// cellsim validate: the numbers of docs/validation.md, measured. Writes DIR/validation.md; with --check FILE
// compares FILE with the fresh page and exits 1 when a number moved or the text differs.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/study/validation_page.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"

namespace cellsim::app {

namespace {

// Tolerance of the check: results are bit-identical for one binary (docs/determinism.md); 0.1 % leaves room for
// a libm that rounds differently elsewhere, and is far below any change of the physics.
constexpr double kPageRelativeTolerance = 1e-3;

struct ValidateArgs {
    std::string out, check;
};

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("--check " + path + ": cannot read the file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int validate(const ValidateArgs& a) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec || !fs::is_directory(a.out)) throw InputError("--out " + a.out + ": cannot create directory");
    const std::string expected = a.check.empty() ? std::string() : readFile(a.check);  // fail before the runs

    std::vector<ValidationRun> runs;
    for (const char* name : {"fresh_cell", "hoop_validation"}) {
        std::fprintf(stderr, "cellsim validate: running %s to its steady state\n", name);
        runs.push_back(runValidationScene(loadScene(resolveScene(name))));
                if (!runs.back().finite || runs.back().stages.empty()) {
            std::fprintf(stderr, "cellsim validate: %s %s; no page written\n", name,
                         runs.back().finite ? "recorded no stage" : "went non-finite");
            return 3;
        }
    }
    const std::string page = validationPage(runs[0], runs[1]);
    const std::string path = (fs::path(a.out) / "validation.md").string();
    writeFileAtomic(path, page);
    std::printf("wrote %s\n", path.c_str());
    if (a.check.empty()) return 0;
    const std::vector<std::string> diffs = comparePages(expected, a.check, page, kPageRelativeTolerance);
    for (const auto& d : diffs) std::fprintf(stderr, "%s\n", d.c_str());
    if (!diffs.empty()) {
        std::fprintf(stderr, "cellsim validate: %s does not match this binary (%zu differences); regenerate it with "
                             "`cellsim validate --out %s`\n",
                     a.check.c_str(), diffs.size(), fs::path(a.check).parent_path().string().c_str());
        return 1;
    }
    std::printf("%s matches this run (every number within %.1f %% or one unit of its last digit)\n", a.check.c_str(),
                100 * kPageRelativeTolerance);
    return 0;
}

}  // namespace

std::function<int()> addValidateCommand(CLI::App& app) {
    auto args = std::make_shared<ValidateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "validate", "run the validation scenes and write validation.md (docs/validation.md is this page)");
    cmd->add_option("--out", args->out, "output directory (validation.md); `--out docs` regenerates the doc page")
        ->required();
    cmd->add_option("--check", args->check,
                    "compare this page (e.g. docs/validation.md) with the fresh one; exit 1 when they differ");
    return [args]() -> int {
        try {
            return validate(*args);
        } catch (const InputError& e) {
            std::cerr << "cellsim validate: error: " << e.what() << "\n";
            return 2;
        }
    };
}

}  // namespace cellsim::app
