#pragma once
// Two snapshots as one comparison figure, at the same scale and with the same colour range.
#include <string>

#include "engine/snapshot.hpp"
#include "render/headless_renderer.hpp"
#include "render/image.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

// options with the view and colour range both panels must share: half_extent_m = the larger of
// the two auto fits (unless set), and an automatic colour range widened to cover both snapshots
// (made fixed). Each panel keeps its own centre (auto: its wall centroid).
RenderOptions sharedPanelOptions(const Snapshot& a, const Snapshot& b, RenderOptions options);

// Renders a and b with sharedPanelOptions, labelled label_a / label_b (bold, before the scene
// name), and composes them left | mid-grey gap | right, the gap 1.2 % of the panel width.
// Output: (2 * width_px + gap) x height_px.
RgbaImage renderSideBySide(HeadlessRenderer& renderer, const Snapshot& a, const Snapshot& b,
                           const RenderOptions& options, const std::string& label_a = "(a)",
                           const std::string& label_b = "(b)");

// The gap renderSideBySide leaves between panels [px].
int sideBySideGap_px(const RenderOptions& options);

}  // namespace cellsim::render
