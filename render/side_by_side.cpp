#include "render/side_by_side.hpp"

#include <algorithm>
#include <cmath>

#include "render/colour_scale.hpp"
#include "render/field.hpp"
#include "render/image_compose.hpp"
#include "render/view_transform.hpp"

namespace cellsim::render {

RenderOptions sharedPanelOptions(const Snapshot& a, const Snapshot& b, RenderOptions options) {
    if (!(options.half_extent_m > 0.0)) {
        auto fit = [&](const Snapshot& s) {
            const WorldPoint centre = options.auto_centre ? wallCentroid(s)
                                                          : WorldPoint{options.centre_x_m, options.centre_y_m};
            return fitHalfExtent_m(s, centre);
        };
        options.half_extent_m = std::max(fit(a), fit(b));
    }
    if (options.range.automatic) {
        // The union of the two panels' own automatic ranges: each centred on its own turgor for pressure.
        const ColourScale sa = resolveColourScale(fieldValues(a, options.field), options, colourCentre(a, options.field));
        const ColourScale sb = resolveColourScale(fieldValues(b, options.field), options, colourCentre(b, options.field));
        options.range = {false, std::min(sa.min_si, sb.min_si), std::max(sa.max_si, sb.max_si)};
    }
    return options;
}

int sideBySideGap_px(const RenderOptions& options) {
    return std::max(2, static_cast<int>(std::lround(0.012 * options.width_px)));
}

RgbaImage renderSideBySide(HeadlessRenderer& renderer, const Snapshot& a, const Snapshot& b,
                           const RenderOptions& options, const std::string& label_a, const std::string& label_b) {
    RenderOptions shared = sharedPanelOptions(a, b, options);
    shared.panel_label = label_a;
    const RgbaImage left = renderer.render(a, shared);
    shared.panel_label = label_b;
    const RgbaImage right = renderer.render(b, shared);
    // A mid-grey gap separates the panels without the weight of a black bar.
    return composeSideBySide(left, right, sideBySideGap_px(options), Rgb8{150, 150, 150});
}

}  // namespace cellsim::render
