// libFuzzer target: any bytes as a scene file. Every rejection must be an InputError (a clear message that
// the CLI turns into exit 2); any other exception, crash, leak or sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "engine/core/input_error.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        cellsim::Scene scene = cellsim::parseScene(text, "fuzz.toml");
        // Build the simulation (the dt guard, the lattice) only for sizes that keep one input fast.
        const auto& g = scene.table("geometry");
        if (g.integer("fluid_particles") <= 2000 && g.integer("wall_beads") <= 2000) {
            cellsim::Simulation sim(std::move(scene));
            sim.run(2);
        }
    } catch (const cellsim::InputError&) {
    }
    return 0;
}
