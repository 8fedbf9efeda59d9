// libFuzzer target: any bytes as a state file for a small scene. Rejections must be InputErrors; a state
// that loads must step without reading out of bounds. Inputs that do not start with the state magic are
// wrapped as the payload of a well-formed header (right length and checksum), so the fuzzer reaches the
// deserializer and the consistency checks instead of stopping at the checksum.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/run/state_file.hpp"
#include "tests/fuzz/fuzz_scene_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    if (size < 8 || std::memcmp(data, "CELLSTAT", 8) != 0) {
        const std::uint64_t n = size, sum = cellsim::fnv1a64(data, size);
        std::vector<std::uint8_t> framed(28);
        std::memcpy(framed.data(), "CELLSTAT", 8);
        std::memcpy(framed.data() + 8, &cellsim::kStateFormatVersion, 4);
        std::memcpy(framed.data() + 12, &n, 8);
        std::memcpy(framed.data() + 20, &sum, 8);
        framed.insert(framed.end(), bytes.begin(), bytes.end());
        bytes = std::move(framed);
    }
    cellsim::Runner runner(cellsim::parseScene(cellsim::fuzz::kSmallScene, "fuzz.toml"));
    try {
        runner.loadBytes(std::move(bytes), "fuzz.state");
        runner.sim().run(2);
    } catch (const cellsim::InputError&) {
    } catch (const cellsim::NumericalFault&) {
        // A loaded state with absurd positions is reported like a blown-up run: also a clear diagnosis.
    }
    return 0;
}
