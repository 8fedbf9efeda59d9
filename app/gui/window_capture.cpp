#include "app/gui/window_capture.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace cellsim::app::gui {

struct WindowCapture::Impl {
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
    PFNGLREADBUFFERPROC ReadBuffer = nullptr;
    PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
    PFNGLREADPIXELSPROC ReadPixels = nullptr;
    std::vector<std::uint8_t> bottom_up;  // reused: a recording reads every frame
};

namespace {

template <class F>
void load(F& f, render::GetProcAddress get_proc, const char* name) {
    f = reinterpret_cast<F>(get_proc(name));
    if (!f) throw std::runtime_error(std::string("WindowCapture: GL function ") + name + " not found");
}

}  // namespace

WindowCapture::WindowCapture(render::GetProcAddress get_proc) : impl_(std::make_unique<Impl>()) {
    load(impl_->BindFramebuffer, get_proc, "glBindFramebuffer");
    load(impl_->ReadBuffer, get_proc, "glReadBuffer");
    load(impl_->PixelStorei, get_proc, "glPixelStorei");
    load(impl_->ReadPixels, get_proc, "glReadPixels");
}

WindowCapture::~WindowCapture() = default;

std::vector<std::uint8_t> WindowCapture::readTopDown(int width_px, int height_px) {
    Impl& g = *impl_;
    const std::size_t row = static_cast<std::size_t>(width_px) * 4;
    g.bottom_up.resize(row * static_cast<std::size_t>(height_px));
    g.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    g.ReadBuffer(GL_BACK);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    g.ReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_UNSIGNED_BYTE, g.bottom_up.data());  // waits for GL
    std::vector<std::uint8_t> top_down(g.bottom_up.size());
    for (int y = 0; y < height_px; ++y)  // GL rows come bottom-up
        std::memcpy(top_down.data() + static_cast<std::size_t>(y) * row,
                    g.bottom_up.data() + static_cast<std::size_t>(height_px - 1 - y) * row, row);
    for (std::size_t i = 3; i < top_down.size(); i += 4) top_down[i] = 255;
    return top_down;
}

}  // namespace cellsim::app::gui
