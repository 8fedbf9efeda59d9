#pragma once
// Particle spacing, which sets the disc size (radius = spacing / 2: neighbouring discs touch).
#include "engine/snapshot.hpp"

namespace cellsim::render {

// Snapshot::particle_spacing_m when the engine filled it (the side of the square each particle's volume
// covers); else h / 1.2 when the snapshot carries a smoothing length (the engine seeds particles at that
// spacing); otherwise the median nearest-neighbour distance over up to 256 sample particles
// (O(256 n), cheap at a few thousand particles); with fewer than two particles, the mean
// wall-bond length; 1 µm if nothing is known.
double particleSpacing_m(const Snapshot& snapshot);

}  // namespace cellsim::render
