#pragma once
// The small scene the state fuzzer loads states into, and whose saved state seeds its corpus.
namespace cellsim::fuzz {

inline const char* kSmallScene = R"(name = "fuzz"
effects = ["continuity_density", "pressure", "morris_viscosity", "wall_fluid_contact", "wall_spring",
           "wall_bending", "leapfrog", "osmotic_transport", "smoothing_rescale"]
[geometry]
fluid_particles = 12
wall_beads = 16
cell_radius_m = 12e-6
)";

}  // namespace cellsim::fuzz
