#pragma once
// Outputs are written to "<path>.tmp-<pid>-<n>" (unique to the writer) and renamed over <path> only when
// complete, so a reader (or a crash) never sees a half-written file and two writers never share a temporary.
#include <fstream>
#include <string>

namespace cellsim {

class AtomicFile {
public:
    explicit AtomicFile(std::string path);  // throws OutputError when it cannot be written
    ~AtomicFile();  // an uncommitted file is removed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ofstream& stream() { return out_; }
    void commit();  // flush, close, rename; throws OutputError naming the path on failure
    const std::string& path() const { return path_; }

private:
    std::string path_, tmp_;
    std::ofstream out_;
    bool committed_ = false;
};

// Whole-file convenience.
void writeFileAtomic(const std::string& path, const std::string& contents);

}  // namespace cellsim
