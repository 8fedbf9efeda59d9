#pragma once
// State files (--save-state / --load-state): magic, format version, payload length, FNV-1a checksum, payload.
// Written to a temporary file and renamed. Loading checks all four and that the state belongs to the scene.
// The payload starts with the record of the scene the run was built from (engine/run/scene_record.hpp).
#include <optional>
#include <string>

#include "engine/run/health.hpp"
#include "engine/run/protocol.hpp"
#include "engine/run/scene_record.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

// 2: dry-matter shares, wall modulus factor; 3: contact pairs carry their force-cutoff split as well;
// 5: the payload starts with the scene record; 6: each cell's fresh water at the payload's end
constexpr std::uint32_t kStateFormatVersion = 6;
// Format 4 is the same payload without the scene record: it still loads, with what it cannot check said.
constexpr std::uint32_t kOldestStateFormatVersion = 4;

// The serialized payload of a run: simulation, protocol and health record (what follows a state file's header).
// The state as bytes; `reuse` lends its memory (pass the previous capture to overwrite it).
// `scene_record` is sceneRecordText(sim.scene()) when the caller keeps it (the runner makes it once, not at
// every capture); null = make it here.
std::vector<std::uint8_t> captureState(Simulation& sim, Protocol& protocol, HealthRecord& health,
                                       std::vector<std::uint8_t> reuse = {}, const std::string* scene_record = nullptr);
void writeStateFile(const std::string& path, const std::vector<std::uint8_t>& payload);

void saveState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health,
               const std::string* scene_record = nullptr);
// Loading returns the record of the scene the state was saved from (none in a format 4 file). InputError.
std::optional<SceneRecord> loadState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health);
// The same from the bytes of a state file (the fuzzer's entry point); `source` names it in messages.
std::optional<SceneRecord> loadStateBytes(std::vector<std::uint8_t> bytes, const std::string& source, Simulation& sim,
                                          Protocol& protocol, HealthRecord& health);
// A payload from captureState (no header): a copy of a run in the same process.
SceneRecord loadStatePayload(std::vector<std::uint8_t> payload, const std::string& source, Simulation& sim,
                             Protocol& protocol, HealthRecord& health);
// Only the scene record of a state file (to choose the scene before loading); checks the header and checksum.
std::optional<SceneRecord> readStateSceneRecord(const std::string& path);

}  // namespace cellsim
