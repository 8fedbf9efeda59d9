#pragma once
// A multisampled framebuffer to draw into, resolved into a single-sampled one for readback.
#include <cstdint>
#include <vector>

#include "render/gl_functions.hpp"

namespace cellsim::render {

class OffscreenTarget {
public:
    // samples <= 1: no multisampling (draw straight into the resolve buffer).
    // More than GL_MAX_SAMPLES is clamped to it.
    OffscreenTarget(const GlFunctions& gl, int samples);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // (Re)allocates for the size if it changed and binds the framebuffer to draw into.
    void bindForDrawing(int width_px, int height_px);
    // Resolves the samples, waits for GL (glFinish inside glReadPixels) and returns
    // width * height * 4 bytes, rows top-down (GL's rows come bottom-up: flipped here).
    void readTopDown(std::vector<std::uint8_t>& rgba);

    int samples() const { return samples_; }

private:
    void release();

    const GlFunctions& gl_;
    int samples_ = 0;
    int width_px_ = 0, height_px_ = 0;
    GLuint multisample_fbo_ = 0, multisample_rbo_ = 0;
    GLuint resolve_fbo_ = 0, resolve_rbo_ = 0;
    std::vector<std::uint8_t> bottom_up_;  // reused between frames
};

}  // namespace cellsim::render
