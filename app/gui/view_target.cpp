// GL/glcorearb.h lives in this file and window_capture.cpp only: ImGui's GL loader header shares its include
// guard (TOOLCHAIN.md), and no file here includes that loader.
#include "app/gui/view_target.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cellsim::app::gui {

struct ViewTarget::Impl {
    PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
    PFNGLVIEWPORTPROC Viewport = nullptr;
    PFNGLCLEARCOLORPROC ClearColor = nullptr;
    PFNGLCLEARPROC Clear = nullptr;
    PFNGLDISABLEPROC Disable = nullptr;
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
    PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
    PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = nullptr;
    PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
    PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC RenderbufferStorageMultisample = nullptr;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
    PFNGLBLITFRAMEBUFFERPROC BlitFramebuffer = nullptr;

    int samples = 0;
    int width_px = 0, height_px = 0;
    GLuint fbo = 0, colour = 0;

    void release() {
        if (fbo) DeleteFramebuffers(1, &fbo);
        if (colour) DeleteRenderbuffers(1, &colour);
        fbo = colour = 0;
        width_px = height_px = 0;
    }
};

namespace {

template <class F>
void load(F& f, render::GetProcAddress get_proc, const char* name) {
    f = reinterpret_cast<F>(get_proc(name));
    if (!f) throw std::runtime_error(std::string("ViewTarget: GL function ") + name + " not found");
}

}  // namespace

ViewTarget::ViewTarget(render::GetProcAddress get_proc, int samples) : impl_(std::make_unique<Impl>()) {
    Impl& g = *impl_;
    load(g.GetIntegerv, get_proc, "glGetIntegerv");
    load(g.Viewport, get_proc, "glViewport");
    load(g.ClearColor, get_proc, "glClearColor");
    load(g.Clear, get_proc, "glClear");
    load(g.Disable, get_proc, "glDisable");
    load(g.GenFramebuffers, get_proc, "glGenFramebuffers");
    load(g.DeleteFramebuffers, get_proc, "glDeleteFramebuffers");
    load(g.BindFramebuffer, get_proc, "glBindFramebuffer");
    load(g.GenRenderbuffers, get_proc, "glGenRenderbuffers");
    load(g.DeleteRenderbuffers, get_proc, "glDeleteRenderbuffers");
    load(g.BindRenderbuffer, get_proc, "glBindRenderbuffer");
    load(g.RenderbufferStorageMultisample, get_proc, "glRenderbufferStorageMultisample");
    load(g.FramebufferRenderbuffer, get_proc, "glFramebufferRenderbuffer");
    load(g.CheckFramebufferStatus, get_proc, "glCheckFramebufferStatus");
    load(g.BlitFramebuffer, get_proc, "glBlitFramebuffer");
    GLint max_samples = 0;
    g.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    g.samples = std::clamp(samples, 0, static_cast<int>(max_samples));
}

ViewTarget::~ViewTarget() { impl_->release(); }

void ViewTarget::clearWindow(int width_px, int height_px, unsigned char r, unsigned char g, unsigned char b) {
    impl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
    impl_->Disable(GL_SCISSOR_TEST);
    impl_->Viewport(0, 0, width_px, height_px);
    impl_->ClearColor(r / 255.0f, g / 255.0f, b / 255.0f, 1.0f);
    impl_->Clear(GL_COLOR_BUFFER_BIT);
}

void ViewTarget::bindForDrawing(int width_px, int height_px) {
    Impl& g = *impl_;
    width_px = std::max(width_px, 1);
    height_px = std::max(height_px, 1);
    if (width_px != g.width_px || height_px != g.height_px) {
        g.release();
        g.GenRenderbuffers(1, &g.colour);
        g.BindRenderbuffer(GL_RENDERBUFFER, g.colour);
        g.RenderbufferStorageMultisample(GL_RENDERBUFFER, g.samples, GL_RGBA8, width_px, height_px);
        g.GenFramebuffers(1, &g.fbo);
        g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
        g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.colour);
        if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("ViewTarget: framebuffer incomplete");
        g.width_px = width_px;
        g.height_px = height_px;
    }
    g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo);
}

void ViewTarget::blitToWindow(int x_px, int y_px) {
    Impl& g = *impl_;
    g.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
    g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    g.Disable(GL_SCISSOR_TEST);
    // A multisample resolve needs equal source and destination sizes; the position may differ.
    g.BlitFramebuffer(0, 0, g.width_px, g.height_px, x_px, y_px, x_px + g.width_px, y_px + g.height_px,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    g.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace cellsim::app::gui
