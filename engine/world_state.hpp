#pragma once
#include "engine/state_archive.hpp"
#include "engine/world.hpp"

namespace cellsim {

// Every field of the world, in a fixed order (state files, the state hash).
void serialize(StateArchive& ar, World& w);

}  // namespace cellsim
