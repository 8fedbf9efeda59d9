#pragma once
// manifest.csv of a frame sequence (file, t_s, turgor_Pa, X_over_X0; in compare mode file, t_s, then turgor and
// X/X0 of each cell), grown one line per frame once that frame's PNG is whole, so an interrupted render leaves a
// manifest of exactly the frames that exist.
#include <cstdio>
#include <mutex>
#include <string>

#include "engine/snapshot.hpp"

namespace cellsim::app {

class FrameManifest {
public:
    // Created (truncated) with its header, of two cells when `pair`; throws OutputError.
    explicit FrameManifest(std::string path, bool pair = false);
    ~FrameManifest();
    FrameManifest(const FrameManifest&) = delete;
    FrameManifest& operator=(const FrameManifest&) = delete;

    // The line of one frame, for add() once its file is written.
    static std::string line(const std::string& file, const Snapshot& s);
    // The line of a compare-mode frame: cell (a), then cell (b), at the same simulated time.
    static std::string pairLine(const std::string& file, const Snapshot& a, const Snapshot& b);
    void add(const std::string& line);  // appended and flushed to the file; safe from any thread
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::mutex mutex_;
};

}  // namespace cellsim::app
