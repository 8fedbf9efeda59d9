#pragma once
// World (metres, y up) to image (pixels, origin top-left, y down) mapping of a frame.
// Public so that tests, figure code and the app (mouse picking) use the renderer's own mapping.
#include "engine/snapshot.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

struct WorldPoint {
    double x_m = 0.0, y_m = 0.0;
};

struct PixelPoint {
    double x_px = 0.0, y_px = 0.0;  // continuous: pixel (i, j) covers [i, i+1) x [j, j+1)
};

struct ViewTransform {
    WorldPoint centre;            // world point shown at the middle of the plot area
    PixelPoint centre_px;         // where it lands in the image
    double pixels_per_m = 1.0;

    PixelPoint toPixel(double x_m, double y_m) const {
        return {centre_px.x_px + (x_m - centre.x_m) * pixels_per_m,
                centre_px.y_px - (y_m - centre.y_m) * pixels_per_m};
    }
    WorldPoint toWorld(double x_px, double y_px) const {
        return {centre.x_m + (x_px - centre_px.x_px) / pixels_per_m,
                centre.y_m - (y_px - centre_px.y_px) / pixels_per_m};
    }
};

// Area centroid of the wall polygon (mean of the beads if it is degenerate; of the fluid if
// there is no wall; the origin if the snapshot is empty).
WorldPoint wallCentroid(const Snapshot& snapshot);

// Half extent that fits the wall band around `centre`, plus a 10 % margin.
double fitHalfExtent_m(const Snapshot& snapshot, WorldPoint centre);

// The view RenderOptions ask for (auto centre / auto extent resolved against the snapshot).
ViewTransform computeViewTransform(const Snapshot& snapshot, const RenderOptions& options);

}  // namespace cellsim::render
