#pragma once
// An output folder held by one command for the whole of its run. The holder creates the folder, takes the lock
// file `.cellsim.lock` in it (an advisory flock: a second cellsim writing there is refused with exit status 2,
// and a lock left by a killed process is free again, since the kernel drops it with the process) and writes the
// marker `PARTIAL` naming the command; the marker goes only when every output is whole (complete()). A folder
// with `PARTIAL` in it holds the outputs of a run that did not finish.
#include <filesystem>
#include <string>
#include <vector>

namespace cellsim::app {

class OutputFolder {
public:
    // Throws InputError when the folder cannot be created or another cellsim process holds it.
    OutputFolder(const std::filesystem::path& dir, const std::string& command);
    ~OutputFolder();  // releases the lock; the marker stays unless complete() was called
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    const std::filesystem::path& path() const { return dir_; }
    // Removes these outputs of an earlier run (files or folders, relative to the folder); returns how many.
    std::size_t clear(const std::vector<std::string>& names);
    // Removes the files named PREFIX...SUFFIX (one of the suffixes) of an earlier run; returns how many.
    std::size_t clearMatching(const std::string& prefix, const std::vector<std::string>& suffixes);
    // Every output is written: the PARTIAL marker is removed.
    void complete();

    static constexpr const char* kLockName = ".cellsim.lock";
    static constexpr const char* kPartialName = "PARTIAL";

private:
    std::filesystem::path dir_;
    int fd_ = -1;
};

}  // namespace cellsim::app
