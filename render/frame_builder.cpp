#include "render/frame_builder.hpp"

#include "render/field.hpp"
#include "render/frame_layout.hpp"
#include "render/overlays.hpp"
#include "render/scene_builder.hpp"

namespace cellsim::render {

DrawList buildDrawList(const Snapshot& snapshot, const RenderOptions& options, FontCache& fonts) {
    const FrameLayout layout = computeFrameLayout(options);
    const ViewTransform view = computeViewTransform(snapshot, options);
    const std::vector<double> values = fieldValues(snapshot, options.field);
    const ColourScale scale = resolveColourScale(values, options, colourCentre(snapshot, options.field));

    DrawList list;
    list.background = options.style.background;
    appendScene(snapshot, options, layout, view, scale, values, list);
    appendHeaderText(snapshot, options, layout, fonts, list.overlay);
    appendColourBar(options, layout, scale, fonts, list.overlay);
    appendScaleBar(options, layout, view, fonts, list.overlay);
    return list;
}

}  // namespace cellsim::render
