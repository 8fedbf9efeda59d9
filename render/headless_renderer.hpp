#pragma once
// cellsim::render::HeadlessRenderer: renders Snapshots to memory with no display and no GPU
// (OSMesa / llvmpipe), for PNG export, figures and tests.
//
//   cellsim::render::HeadlessRenderer renderer;            // 4x multisampling
//   cellsim::render::RenderOptions options;                // 1024 x 1024, pressure, auto range
//   std::vector<std::uint8_t> rgba = renderer.renderRGBA(snapshot, options);
//   cellsim::render::writePngAtomic("frame.png", options.width_px, options.height_px, rgba);
//
// Each instance owns its own OSMesa context, made current on the calling thread at every call.
// Use an instance from the thread that created it; two instances on two threads render at the
// same time (tested).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/image.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

class HeadlessRenderer {
public:
    // msaa_samples: every primitive is anti-aliased in its shader (discs, segments, text), so none are needed;
    // > 1 multisamples on top, at a cost (render_bench times both). Clamped to what the driver offers.
    // Throws std::runtime_error if no OSMesa 3.3 core context can be made.
    explicit HeadlessRenderer(int msaa_samples = 0);
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // width_px * height_px * 4 bytes, rows top-down, alpha 255 everywhere.
    std::vector<std::uint8_t> renderRGBA(const Snapshot& snapshot, const RenderOptions& options);
    RgbaImage render(const Snapshot& snapshot, const RenderOptions& options);

    int msaaSamples() const;         // after clamping
    std::string glVersion() const;
    std::string glRenderer() const;

    // Wall-clock cost of the last render, for benchmarks.
    struct Timing {
        double draw_ms = 0.0;      // building the draw list + GL submission + glFinish
        double readback_ms = 0.0;  // multisample resolve + glReadPixels + row flip
    };
    Timing lastTiming() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cellsim::render
