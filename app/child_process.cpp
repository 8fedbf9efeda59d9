#include "app/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

extern char** environ;

namespace cellsim::app {

int runProgram(const std::vector<std::string>& argv, const std::filesystem::path& cwd, const std::filesystem::path& log) {
    if (argv.empty()) return -1;
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    if (posix_spawn_file_actions_init(&actions) != 0) return -1;
    // The log is opened after the change of folder, so a relative `log` is relative to `cwd`: give it absolute.
    const std::string log_path = std::filesystem::absolute(log).string();
    int rc = posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
    if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (rc == 0) rc = posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    pid_t pid = -1;
    if (rc == 0) rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return -1;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool plotWithGnuplot(const std::string& command, const std::filesystem::path& folder, const std::string& script,
                     const std::string& png) {
    const std::filesystem::path log = folder / "gnuplot.log";
    if (runProgram({"gnuplot", script}, folder, log) == 0) {
        std::printf("wrote %s\n", (folder / png).c_str());
        return true;
    }
    std::fprintf(stderr, "%s: gnuplot failed or is missing (see %s); the CSV and script are written\n", command.c_str(),
                 log.c_str());
    return false;
}

}  // namespace cellsim::app
