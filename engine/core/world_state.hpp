#pragma once
#include "engine/core/state_archive.hpp"
#include "engine/core/world.hpp"

namespace cellsim {

// Every field of the world, in a fixed order (state files, the state hash).
void serialize(StateArchive& ar, World& w);

// After loading: every per-particle array has its particle count, every pair index is in range, every
// number that must be positive is. Throws InputError (via ar.fail) naming what is inconsistent.
void validateLoadedWorld(const StateArchive& ar, const World& w);

}  // namespace cellsim
