#pragma once
// manifest.csv of a frame sequence (file, t_s, turgor_Pa, X_over_X0), grown one line per frame once that
// frame's PNG is whole, so an interrupted render leaves a manifest of exactly the frames that exist.
#include <cstdio>
#include <mutex>
#include <string>

#include "engine/snapshot.hpp"

namespace cellsim::app {

class FrameManifest {
public:
    explicit FrameManifest(std::string path);  // created (truncated) with its header; throws OutputError
    ~FrameManifest();
    FrameManifest(const FrameManifest&) = delete;
    FrameManifest& operator=(const FrameManifest&) = delete;

    // The line of one frame, for add() once its file is written.
    static std::string line(const std::string& file, const Snapshot& s);
    void add(const std::string& line);  // appended and flushed to the file; safe from any thread
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::mutex mutex_;
};

}  // namespace cellsim::app
