// Writes a valid state file of the fuzzer's small scene (after 300 steps), the seed of the state corpus.
#include <cstdio>

#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "tests/fuzz/fuzz_scene_text.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_state_seed FILE\n");
        return 2;
    }
    cellsim::Runner runner(cellsim::parseScene(cellsim::fuzz::kSmallScene, "fuzz.toml"));
    while (runner.advance(cellsim::RunTarget{300 * 5e-9, false})) {
    }
    runner.save(argv[1]);
    return 0;
}
