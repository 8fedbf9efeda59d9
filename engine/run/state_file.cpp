#include "engine/run/state_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"

namespace cellsim {

namespace {
constexpr char kMagic[8] = {'C', 'E', 'L', 'L', 'S', 'T', 'A', 'T'};
constexpr std::size_t kHeader = 8 + 4 + 8 + 8;
}  // namespace

std::vector<std::uint8_t> captureState(Simulation& sim, Protocol& protocol, HealthRecord& health,
                                       std::vector<std::uint8_t> reuse, const std::string* scene_record) {
    StateArchive ar = StateArchive::writer(std::move(reuse));
    std::string record = scene_record ? *scene_record : sceneRecordText(sim.scene());
    ar.io(record);
    sim.serialize(ar);
    protocol.serialize(ar);
    health.serialize(ar);
    protocol.serializeFreshCellWater(ar);
    return std::move(ar).release();
}

void saveState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health,
               const std::string* scene_record) {
    writeStateFile(path, captureState(sim, protocol, health, {}, scene_record));
}

void writeStateFile(const std::string& path, const std::vector<std::uint8_t>& payload) {
    const std::uint64_t size = payload.size(), sum = fnv1a64(payload.data(), payload.size());
    AtomicFile f(path);
    auto& o = f.stream();
    o.write(kMagic, 8);
    o.write(reinterpret_cast<const char*>(&kStateFormatVersion), 4);
    o.write(reinterpret_cast<const char*>(&size), 8);
    o.write(reinterpret_cast<const char*>(&sum), 8);
    o.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
    f.commit();
}

namespace {

std::vector<std::uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open state file");
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The header checked; returns the format version and leaves the payload in `bytes`.
std::uint32_t checkHeader(std::vector<std::uint8_t>& bytes, const std::string& path) {
    if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw InputError(path + ": not a cellsim state file (bad magic)");
    std::uint32_t version = 0;
    std::uint64_t size = 0, sum = 0;
    std::memcpy(&version, bytes.data() + 8, 4);
    std::memcpy(&size, bytes.data() + 12, 8);
    std::memcpy(&sum, bytes.data() + 20, 8);
    if (version < kOldestStateFormatVersion || version > kStateFormatVersion)
        throw InputError(path + ": state format version " + std::to_string(version) + ", expected " +
                         std::to_string(kOldestStateFormatVersion) + " to " + std::to_string(kStateFormatVersion));
    if (size != bytes.size() - kHeader)
        throw InputError(path + ": state file length " + std::to_string(bytes.size() - kHeader) +
                         " bytes, header says " + std::to_string(size) + " (truncated or padded)");
    bytes.erase(bytes.begin(), bytes.begin() + kHeader);
    if (fnv1a64(bytes.data(), bytes.size()) != sum) throw InputError(path + ": state file checksum mismatch");
    return version;
}

SceneRecord readRecord(StateArchive& ar, const std::string& path) {
    std::string text;
    ar.io(text);
    return parseSceneRecord(text, path);
}

std::optional<SceneRecord> loadPayload(std::vector<std::uint8_t> payload, std::uint32_t version,
                                       const std::string& path, Simulation& sim, Protocol& protocol,
                                       HealthRecord& health) {
    StateArchive ar = StateArchive::reader(std::move(payload), path);
    std::optional<SceneRecord> record;
    if (version >= 5) record = readRecord(ar, path);
    sim.serialize(ar);
    protocol.serialize(ar);
    health.serialize(ar);
    if (version >= 6) protocol.serializeFreshCellWater(ar);
    if (!ar.atEnd()) ar.fail("unexpected data after the end");
    return record;
}

}  // namespace

std::optional<SceneRecord> loadState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health) {
    return loadStateBytes(readBytes(path), path, sim, protocol, health);
}

std::optional<SceneRecord> loadStateBytes(std::vector<std::uint8_t> bytes, const std::string& path, Simulation& sim,
                                          Protocol& protocol, HealthRecord& health) {
    const std::uint32_t version = checkHeader(bytes, path);
    return loadPayload(std::move(bytes), version, path, sim, protocol, health);
}

SceneRecord loadStatePayload(std::vector<std::uint8_t> payload, const std::string& path, Simulation& sim,
                             Protocol& protocol, HealthRecord& health) {
    return *loadPayload(std::move(payload), kStateFormatVersion, path, sim, protocol, health);
}

std::optional<SceneRecord> readStateSceneRecord(const std::string& path) {
    std::vector<std::uint8_t> bytes = readBytes(path);
    if (checkHeader(bytes, path) < 5) return std::nullopt;
    StateArchive ar = StateArchive::reader(std::move(bytes), path);
    return readRecord(ar, path);
}

}  // namespace cellsim
