#include "engine/core/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "engine/core/input_error.hpp"

namespace cellsim {

namespace {
// "<path>.tmp-<pid>-<n>": unique to this writer, so two processes (or two writers in one) writing the same
// path never share a temporary file; the last rename wins with a whole file.
std::string temporaryPathFor(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temporaryPathFor(path_)) {
    if (std::filesystem::is_directory(path_))
        throw OutputError(path_ + ": is a directory, expected a file path to write");
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw OutputError(path_ + ": cannot write (the folder is missing or not writable)");
    out_.precision(17);
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        out_.close();
        std::error_code ec;
        std::filesystem::remove(tmp_, ec);
    }
}

void AtomicFile::commit() {
    out_.flush();
    if (!out_) throw OutputError(path_ + ": write failed (disk full?)");
    out_.close();
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) throw OutputError(path_ + ": cannot rename " + tmp_ + " over it: " + ec.message());
    committed_ = true;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
    AtomicFile f(path);
    f.stream() << contents;
    f.commit();
}

}  // namespace cellsim
