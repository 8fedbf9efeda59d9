#include "app/frame_manifest.hpp"

#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim::app {

FrameManifest::FrameManifest(std::string path, bool pair) : path_(std::move(path)) {
    file_ = std::fopen(path_.c_str(), "w");
    if (!file_) throw OutputError(path_ + ": cannot write");
    add(pair ? "file,t_s,turgor_a_Pa,X_over_X0_a,turgor_b_Pa,X_over_X0_b\n" : "file,t_s,turgor_Pa,X_over_X0\n");
}

FrameManifest::~FrameManifest() {
    if (file_) std::fclose(file_);
}

std::string FrameManifest::line(const std::string& file, const Snapshot& s) {
    std::ostringstream o;
    o.precision(17);
    o << file << ',' << s.time_s << ',' << s.turgor_Pa << ',' << s.moisture_ratio << '\n';
    return o.str();
}

std::string FrameManifest::pairLine(const std::string& file, const Snapshot& a, const Snapshot& b) {
    std::ostringstream o;
    o.precision(17);
    o << file << ',' << a.time_s << ',' << a.turgor_Pa << ',' << a.moisture_ratio << ',' << b.turgor_Pa << ','
      << b.moisture_ratio << '\n';
    return o.str();
}

void FrameManifest::add(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    // One write of the whole line: a process killed in between leaves the file without it, not with half.
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        throw OutputError(path_ + ": write failed (disk full?)");
}

}  // namespace cellsim::app
