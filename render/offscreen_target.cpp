#include "render/offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace cellsim::render {
namespace {

void checkComplete(const GlFunctions& gl, const char* which) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error(std::string("OffscreenTarget: ") + which + " framebuffer incomplete (status " +
                                 std::to_string(status) + ")");
    }
}

}  // namespace

OffscreenTarget::OffscreenTarget(const GlFunctions& gl, int samples) : gl_(gl) {
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = samples <= 1 ? 0 : std::min(samples, static_cast<int>(max_samples));
    if (samples_ == 1) samples_ = 0;
}

OffscreenTarget::~OffscreenTarget() { release(); }

void OffscreenTarget::release() {
    const GLuint framebuffers[] = {multisample_fbo_, resolve_fbo_};
    const GLuint renderbuffers[] = {multisample_rbo_, resolve_rbo_};
    gl_.DeleteFramebuffers(2, framebuffers);   // zero names are ignored
    gl_.DeleteRenderbuffers(2, renderbuffers);
    multisample_fbo_ = multisample_rbo_ = resolve_fbo_ = resolve_rbo_ = 0;
    width_px_ = height_px_ = 0;
}

void OffscreenTarget::bindForDrawing(int width_px, int height_px) {
    if (width_px <= 0 || height_px <= 0) {
        throw std::invalid_argument("OffscreenTarget: size " + std::to_string(width_px) + " x " +
                                    std::to_string(height_px));
    }
    if (width_px != width_px_ || height_px != height_px_) {
        release();
        gl_.GenFramebuffers(1, &resolve_fbo_);
        gl_.GenRenderbuffers(1, &resolve_rbo_);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, resolve_rbo_);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rbo_);
        checkComplete(gl_, "resolve");
        if (samples_ > 0) {
            gl_.GenFramebuffers(1, &multisample_fbo_);
            gl_.GenRenderbuffers(1, &multisample_rbo_);
            gl_.BindRenderbuffer(GL_RENDERBUFFER, multisample_rbo_);
            gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_px, height_px);
            gl_.BindFramebuffer(GL_FRAMEBUFFER, multisample_fbo_);
            gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, multisample_rbo_);
            checkComplete(gl_, "multisample");
        }
        throwOnGlError(gl_, "OffscreenTarget allocation");
        width_px_ = width_px;
        height_px_ = height_px;
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, samples_ > 0 ? multisample_fbo_ : resolve_fbo_);
}

void OffscreenTarget::readTopDown(std::vector<std::uint8_t>& rgba) {
    if (samples_ > 0) {
        gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, multisample_fbo_);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
        gl_.BlitFramebuffer(0, 0, width_px_, height_px_, 0, 0, width_px_, height_px_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const std::size_t row_bytes = static_cast<std::size_t>(width_px_) * 4;
    bottom_up_.resize(row_bytes * height_px_);
    gl_.ReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
    throwOnGlError(gl_, "OffscreenTarget readback");
    rgba.resize(bottom_up_.size());
    for (int row = 0; row < height_px_; ++row) {
        std::memcpy(rgba.data() + row * row_bytes, bottom_up_.data() + (height_px_ - 1 - row) * row_bytes, row_bytes);
    }
}

}  // namespace cellsim::render
