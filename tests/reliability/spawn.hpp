#pragma once
// Runs the cellsim binary with an argument vector (no shell: paths with quotes or $(...) stay names) and a
// time bound, for the tests that check what a user's input can do to the process.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace cellsim::test {

struct Outcome {
    bool started = false;
    bool timed_out = false;  // killed after the bound
    int signal = 0;          // the signal that ended it, 0 if it exited
    int status = -1;         // exit status when it exited
    std::string output;      // stdout and stderr
};

// The binary under test: CELLSIM_TEST_BINARY when set (to run these tests against another build), else this one.
inline std::string cellsimBinary() {
    const char* other = std::getenv("CELLSIM_TEST_BINARY");
    return other && *other ? other : CELLSIM_BINARY;
}

inline pid_t spawnCellsim(const std::vector<std::string>& args, const std::filesystem::path& log) {
    std::vector<std::string> argv = {cellsimBinary()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    pid_t pid = -1;
    if (posix_spawn(&pid, c[0], &fa, nullptr, c.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
    return pid;
}

inline Outcome waitFor(pid_t pid, const std::filesystem::path& log, double bound_s) {
    Outcome o;
    if (pid <= 0) return o;
    o.started = true;
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > bound_s) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            o.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!o.timed_out) {
        if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
        if (WIFEXITED(status)) o.status = WEXITSTATUS(status);
    }
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    o.output = ss.str();
    return o;
}

// Runs `cellsim args...` to its end or `bound_s`, whichever is first.
inline Outcome runCellsim(const std::vector<std::string>& args, double bound_s = 60) {
    static int counter = 0;
    const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                      ("cellsim_spawn_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log");
    Outcome o = waitFor(spawnCellsim(args, log), log, bound_s);
    std::error_code ec;
    std::filesystem::remove(log, ec);
    return o;
}

inline std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace cellsim::test
