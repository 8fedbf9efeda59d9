#pragma once
// Snapshot + options -> everything one frame draws (CPU only; no GL).
#include "engine/snapshot.hpp"
#include "render/draw_list.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

DrawList buildDrawList(const Snapshot& snapshot, const RenderOptions& options, FontCache& fonts);

}  // namespace cellsim::render
