#include "render/headless_renderer.hpp"

#include <chrono>

#include "render/gl_functions.hpp"
#include "render/offscreen_target.hpp"
#include "render/osmesa_context.hpp"
#include "render/renderer.hpp"

namespace cellsim::render {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

// Member order is destruction order reversed: the GL objects (target, renderer) go while the
// context still exists.
struct HeadlessRenderer::Impl {
    explicit Impl(int samples)
        : gl(loadGlFunctions(&OsMesaContext::getProcAddress)),
          target(gl, samples),
          renderer(&OsMesaContext::getProcAddress) {}
    OsMesaContext context;   // created (and made current) first
    GlFunctions gl;          // for the framebuffer objects; Renderer keeps its own table
    OffscreenTarget target;
    Renderer renderer;
    Timing timing;

    ~Impl() { context.makeCurrent(); }  // runs before the members are destroyed
};

HeadlessRenderer::HeadlessRenderer(int msaa_samples) : impl_(std::make_unique<Impl>(msaa_samples)) {}

HeadlessRenderer::~HeadlessRenderer() = default;

std::vector<std::uint8_t> HeadlessRenderer::renderRGBA(const Snapshot& snapshot, const RenderOptions& options) {
    Impl& d = *impl_;
    d.context.makeCurrent();
    const auto start = std::chrono::steady_clock::now();
    d.target.bindForDrawing(options.width_px, options.height_px);
    d.renderer.draw(snapshot, options);
    d.gl.Finish();
    throwOnGlError(d.gl, "HeadlessRenderer::renderRGBA");
    d.timing.draw_ms = millisecondsSince(start);

    const auto readback_start = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> rgba;
    d.target.readTopDown(rgba);
    d.timing.readback_ms = millisecondsSince(readback_start);
    return rgba;
}

RgbaImage HeadlessRenderer::render(const Snapshot& snapshot, const RenderOptions& options) {
    return {options.width_px, options.height_px, renderRGBA(snapshot, options)};
}

int HeadlessRenderer::msaaSamples() const { return impl_->target.samples(); }
std::string HeadlessRenderer::glVersion() const { return impl_->renderer.glVersion(); }
std::string HeadlessRenderer::glRenderer() const { return impl_->renderer.glRenderer(); }
HeadlessRenderer::Timing HeadlessRenderer::lastTiming() const { return impl_->timing; }

}  // namespace cellsim::render
