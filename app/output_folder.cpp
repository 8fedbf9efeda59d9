#include "app/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"

namespace cellsim::app {

namespace fs = std::filesystem;

namespace {
std::string readSmallFile(const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}
}  // namespace

OutputFolder::OutputFolder(const fs::path& dir, const std::string& command) : dir_(dir) {
    std::error_code ec;
    if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
        throw InputError("--out " + dir_.string() + ": exists and is not a folder");
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_)) throw InputError("--out " + dir_.string() + ": cannot create the folder (" + ec.message() + ")");
    const fs::path lock = dir_ / kLockName;
    // Open, lock, then check that the file locked is still the one at the path: a holder that finished
    // unlinks it, and a lock on the unlinked file would hold nothing.
    for (int attempt = 0; attempt < 100; ++attempt) {
        fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw InputError("--out " + dir_.string() + ": cannot write in the folder (" + std::strerror(errno) + ")");
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            const std::string holder = readSmallFile(lock);
            ::close(fd_);
            fd_ = -1;
            throw InputError("--out " + dir_.string() + ": another cellsim is writing there (" +
                             (holder.empty() ? std::string("its lock file ") + kLockName : holder) +
                             "); wait for it to finish or choose another folder");
        }
        struct stat held{}, at_path{};
        if (::fstat(fd_, &held) == 0 && ::stat(lock.c_str(), &at_path) == 0 && held.st_ino == at_path.st_ino &&
            held.st_dev == at_path.st_dev)
            break;
        ::close(fd_);
        fd_ = -1;
    }
    if (fd_ < 0) throw InputError("--out " + dir_.string() + ": cannot take the lock file " + kLockName);
    std::ostringstream who;
    const std::time_t now = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
    who << "cellsim " << command << ", pid " << ::getpid() << ", since " << when << "\n";
    const std::string text = who.str();
    if (::ftruncate(fd_, 0) != 0 || ::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
        // The lock itself holds; the text only helps the message of a second run.
    }
    writeFileAtomic((dir_ / kPartialName).string(),
                    "This folder holds the outputs of `" + text.substr(0, text.size() - 1) +
                        "` that has not finished (it is running, or it was interrupted): files here may be missing, "
                        "from an earlier run, or cover only part of the run.\n");
}

OutputFolder::~OutputFolder() {
    if (fd_ < 0) return;
    std::error_code ec;
    fs::remove(dir_ / kLockName, ec);  // unlinked while still held, so no other process locks a stale copy
    ::close(fd_);
}

std::size_t OutputFolder::clear(const std::vector<std::string>& names) {
    std::size_t n = 0;
    for (const auto& name : names) {
        std::error_code ec;
        const auto removed = fs::remove_all(dir_ / name, ec);
        if (ec) throw OutputError((dir_ / name).string() + ": cannot remove the earlier run's output: " + ec.message());
        if (removed != static_cast<std::uintmax_t>(-1)) n += removed;
    }
    return n;
}

std::size_t OutputFolder::clearMatching(const std::string& prefix, const std::vector<std::string>& suffixes) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        for (const auto& suffix : suffixes)
            if (name.size() >= prefix.size() + suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
                names.push_back(name);
                break;
            }
    }
    return clear(names);
}

void OutputFolder::complete() {
    std::error_code ec;
    fs::remove(dir_ / kPartialName, ec);
    if (ec) throw OutputError((dir_ / kPartialName).string() + ": cannot remove the marker: " + ec.message());
}

}  // namespace cellsim::app
