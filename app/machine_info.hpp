#pragma once
// What a benchmark record says about where and from what it was measured: the CPU, its logical core count,
// the date, and the commit the binary was built from.
#include <string>

namespace cellsim::app {

struct MachineInfo {
    std::string cpu_model;  // "model name" of /proc/cpuinfo ("unknown" where there is none)
    unsigned logical_cpus = 0;
    std::string date_utc;   // ISO 8601, e.g. 2026-12-21T14:05:00Z
    std::string commit;     // `git describe --always --dirty` at build time ("unknown" outside a git tree)
};

MachineInfo currentMachine();

// A directory name for the machine's results: the CPU model and core count in lower case, words joined by
// '-', e.g. "amd-epyc-2cpu".
std::string machineDirectoryName(const MachineInfo& m);

// One CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvField(const std::string& s);

}  // namespace cellsim::app
