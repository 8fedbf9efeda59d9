#include "app/machine_info.hpp"

#include <cctype>
#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include "build_commit.hpp"

namespace cellsim::app {

namespace {

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) != 0) continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        std::string v = line.substr(colon + 1);
        const auto b = v.find_first_not_of(" \t"), e = v.find_last_not_of(" \t\r");
        if (b != std::string::npos) return v.substr(b, e - b + 1);
    }
    return "unknown";
}

std::string utcNow() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace

MachineInfo currentMachine() {
    return {cpuModel(), std::thread::hardware_concurrency(), utcNow(), CELLSIM_BUILD_COMMIT};
}

std::string machineDirectoryName(const MachineInfo& m) {
    std::string name;
    bool gap = false;
    for (char c : m.cpu_model + " " + std::to_string(m.logical_cpus) + "cpu") {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            if (gap && !name.empty()) name += '-';
            name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            gap = false;
        } else {
            gap = true;
        }
    }
    return name;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace cellsim::app
