// libFuzzer target: any argument vector for the command line. The bytes are split at NUL into arguments and run
// through the real parser and each command's checks with `--check` appended (every input and path checked,
// nothing run or written), in a scratch folder. Must return 0, 2 or 3 with no exception escaping, no crash
// and no sanitizer report. Vectors that would start long work without --check (no subcommand: the main job;
// bench, figure3, gui, sweep-state) or name paths outside the scratch folder ('/' in an argument) are skipped.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"

namespace {

bool skipped(const std::vector<std::string>& args) {
    if (args.empty()) return true;
    bool command = false;
    for (const auto& a : args) {
        if (a.find('/') != std::string::npos || a.find("..") != std::string::npos) return true;
        if (a == "bench" || a == "figure3" || a == "gui" || a == "sweep-state") return true;
        command = command || a == "run" || a == "sweep" || a == "render" || a == "scenes" || a == "effects";
    }
    return !command;
}

}  // namespace

// libFuzzer reads its corpus folders and writes crash files after this returns, relative to the working
// directory: those paths are made absolute (and artifacts sent to the starting folder) before moving to scratch.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    static std::vector<std::string> kept;
    static std::vector<char*> rewritten;
    const std::filesystem::path start = std::filesystem::current_path();
    bool artifactPrefixGiven = false;
    for (int i = 0; i < *argc; ++i) {
        std::string a = (*argv)[i];
        if (a.rfind("-artifact_prefix=", 0) == 0) artifactPrefixGiven = true;
        if (i > 0 && !a.empty() && a[0] != '-' && std::filesystem::exists(a)) a = std::filesystem::absolute(a).string();
        kept.push_back(a);
    }
    if (!artifactPrefixGiven) kept.push_back("-artifact_prefix=" + start.string() + "/");
    for (auto& a : kept) rewritten.push_back(a.data());
    rewritten.push_back(nullptr);
    *argc = static_cast<int>(kept.size());
    *argv = rewritten.data();

    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("cellsim_fuzz_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::filesystem::current_path(dir);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
        if (data[i] == 0) args.emplace_back();
        else args.back() += static_cast<char>(data[i]);
    }
    if (skipped(args)) return 0;
    std::vector<std::string> argv = {"cellsim"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--check");
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    const int status = cellsim::app::runCommandLine(static_cast<int>(argv.size()), c.data());
    if (status != 0 && status != 2 && status != 3) std::abort();
    return 0;
}
