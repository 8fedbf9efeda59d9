#include "app/option_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cellsim::app {

CLI::Validator positiveSeconds(double max_s) {
    std::ostringstream desc;
    desc << "SECONDS in (0, " << max_s << "]";
    return CLI::Validator(
        [max_s](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            const double v = std::strtod(begin, &end);
            if (end == begin || *end != '\0') return "'" + text + "' is not a number (expected seconds, e.g. 50e-6)";
            if (!std::isfinite(v)) return "'" + text + "' must be a finite number of seconds";
            std::ostringstream o;
            o.precision(6);
            if (!(v > 0)) return "'" + text + "' must be above 0 s";
            if (v > max_s) {
                o << "'" << text << "' must be at most " << max_s << " s of simulated time";
                return o.str();
            }
            return {};
        },
        desc.str());
}

}  // namespace cellsim::app

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/core/input_error.hpp"

namespace cellsim::app {

namespace fs = std::filesystem;

void requireInputFile(const std::string& path, const std::string& option) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw InputError(option + " " + path + ": no such file");
    if (fs::is_directory(st)) throw InputError(option + " " + path + ": is a folder, expected a file");
    if (!fs::is_regular_file(st)) throw InputError(option + " " + path + ": not a regular file");
    if (!std::ifstream(path, std::ios::binary)) throw InputError(option + " " + path + ": cannot be read (permissions?)");
}

void requireOutputFilePath(const std::string& path, const std::string& option) {
    std::error_code ec;
    if (path.empty()) throw InputError(option + ": expected a file path");
    if (fs::is_directory(path, ec)) throw InputError(option + " " + path + ": is a folder, expected a file path");
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    if (!fs::is_directory(folder, ec))
        throw InputError(option + " " + path + ": the folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0)
        throw InputError(option + " " + path + ": the folder " + folder.string() + " is not writable");
}

}  // namespace cellsim::app

namespace cellsim::app {

void requireAtLeastOneStep(double interval_s, double dt_s, const std::string& option) {
    if (interval_s <= 0 || interval_s >= dt_s) return;
    std::ostringstream o;
    o.precision(6);
    o << option << " " << interval_s << " s is shorter than the time step dt = " << dt_s
      << " s: every output would repeat the same state; expected at least " << dt_s << " s";
    throw InputError(o.str());
}

}  // namespace cellsim::app
