#pragma once
// What presses the cell in a snapshot (docs/compression.md): the rigid plates, two slabs normal to the
// compression axis with their inner faces at the plate surfaces, a quarter longer than the cell on each side;
// and the probe, a disc of its radius.
#include "engine/snapshot.hpp"
#include "render/draw_list.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

void appendLoadingTools(const Snapshot& snapshot, const ViewTransform& view, DrawLayer& out);

}  // namespace cellsim::render
