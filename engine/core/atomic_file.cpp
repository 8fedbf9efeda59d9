#include "engine/core/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace cellsim {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error(path_ + ": cannot write (" + tmp_ + ")");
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
    if (!out_) throw std::runtime_error(path_ + ": write failed");
    out_.close();
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) throw std::runtime_error(path_ + ": cannot rename " + tmp_ + ": " + ec.message());
    committed_ = true;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
    AtomicFile f(path);
    f.stream() << contents;
    f.commit();
}

}  // namespace cellsim
