#pragma once
// State files (--save-state / --load-state): magic, format version, payload length, FNV-1a checksum, payload.
// Written to a temporary file and renamed. Loading checks all four and that the state belongs to the scene.
#include <string>

#include "engine/run/health.hpp"
#include "engine/run/protocol.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

// 2: dry-matter shares, wall modulus factor; 3: contact pairs carry their force-cutoff split as well
constexpr std::uint32_t kStateFormatVersion = 4;

// The serialized payload of a run: simulation, protocol and health record (what follows a state file's header).
// The state as bytes; `reuse` lends its memory (pass the previous capture to overwrite it).
std::vector<std::uint8_t> captureState(Simulation& sim, Protocol& protocol, HealthRecord& health,
                                       std::vector<std::uint8_t> reuse = {});
void writeStateFile(const std::string& path, const std::vector<std::uint8_t>& payload);

void saveState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health);
void loadState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health);  // InputError
// The same from the bytes of a state file (the fuzzer's entry point); `source` names it in messages.
void loadStateBytes(std::vector<std::uint8_t> bytes, const std::string& source, Simulation& sim, Protocol& protocol,
                    HealthRecord& health);
// A payload from captureState (no header): a copy of a run in the same process.
void loadStatePayload(std::vector<std::uint8_t> payload, const std::string& source, Simulation& sim,
                      Protocol& protocol, HealthRecord& health);

}  // namespace cellsim
