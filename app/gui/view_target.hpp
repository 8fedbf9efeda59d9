#pragma once
// ViewTarget: where the project Renderer draws the cell in the window. The Renderer always draws at viewport
// (0, 0); drawing into this multisampled framebuffer and blitting it to any rectangle of the window lets the
// cell sit between the panels. The blit also resolves the samples (the window itself has none, so ImGui's
// own anti-aliasing and the screenshot read-back stay simple).
// Use on the thread that owns the GL context. Includes no GL header (see window_capture.hpp for why).
#include <memory>

#include "render/get_proc_address.hpp"

namespace cellsim::app::gui {

class ViewTarget {
public:
    // Throws std::runtime_error when a GL function is missing.
    ViewTarget(render::GetProcAddress get_proc, int samples);
    ~ViewTarget();
    ViewTarget(const ViewTarget&) = delete;
    ViewTarget& operator=(const ViewTarget&) = delete;

    // Clears the whole window (framebuffer 0) to an 8-bit colour.
    void clearWindow(int width_px, int height_px, unsigned char r, unsigned char g, unsigned char b);
    // (Re)allocates for the size and binds the target: the Renderer then draws into it.
    void bindForDrawing(int width_px, int height_px);
    // Copies the drawing to the window rectangle whose lower-left corner is (x_px, y_px) from the bottom
    // left, and binds the window's framebuffer again.
    void blitToWindow(int x_px, int y_px);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cellsim::app::gui
