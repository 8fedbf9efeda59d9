#include "engine/run/state_file.hpp"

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
                                       std::vector<std::uint8_t> reuse) {
    StateArchive ar = StateArchive::writer(std::move(reuse));
    sim.serialize(ar);
    protocol.serialize(ar);
    health.serialize(ar);
    return std::move(ar).release();
}

void saveState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health) {
    writeStateFile(path, captureState(sim, protocol, health));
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

void loadState(const std::string& path, Simulation& sim, Protocol& protocol, HealthRecord& health) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open state file");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    loadStateBytes(std::move(bytes), path, sim, protocol, health);
}

void loadStateBytes(std::vector<std::uint8_t> bytes, const std::string& path, Simulation& sim, Protocol& protocol,
                    HealthRecord& health) {
    if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw InputError(path + ": not a cellsim state file (bad magic)");
    std::uint32_t version = 0;
    std::uint64_t size = 0, sum = 0;
    std::memcpy(&version, bytes.data() + 8, 4);
    std::memcpy(&size, bytes.data() + 12, 8);
    std::memcpy(&sum, bytes.data() + 20, 8);
    if (version != kStateFormatVersion)
        throw InputError(path + ": state format version " + std::to_string(version) + ", expected " +
                         std::to_string(kStateFormatVersion));
    if (size != bytes.size() - kHeader)
        throw InputError(path + ": state file length " + std::to_string(bytes.size() - kHeader) +
                         " bytes, header says " + std::to_string(size) + " (truncated or padded)");
    std::vector<std::uint8_t> payload(bytes.begin() + kHeader, bytes.end());
    if (fnv1a64(payload.data(), payload.size()) != sum) throw InputError(path + ": state file checksum mismatch");
    loadStatePayload(std::move(payload), path, sim, protocol, health);
}

void loadStatePayload(std::vector<std::uint8_t> payload, const std::string& path, Simulation& sim,
                      Protocol& protocol, HealthRecord& health) {
    StateArchive ar = StateArchive::reader(std::move(payload), path);
    sim.serialize(ar);
    protocol.serialize(ar);
    health.serialize(ar);
    if (!ar.atEnd()) ar.fail("unexpected data after the end");
}

}  // namespace cellsim
