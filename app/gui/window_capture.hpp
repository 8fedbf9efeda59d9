#pragma once
// Reads the window's back buffer (everything drawn this frame, UI included) as top-down RGBA for PNGs.
// Call after drawing and before swapping buffers. Includes no GL header: GL/glcorearb.h and ImGui's GL
// loader share an include guard, so GL types stay inside the .cpp files.
#include <cstdint>
#include <memory>
#include <vector>

#include "render/get_proc_address.hpp"

namespace cellsim::app::gui {

class WindowCapture {
public:
    explicit WindowCapture(render::GetProcAddress get_proc);  // throws std::runtime_error if GL lacks a function
    ~WindowCapture();
    WindowCapture(const WindowCapture&) = delete;
    WindowCapture& operator=(const WindowCapture&) = delete;

    // width_px * height_px * 4 bytes, rows top-down, alpha 255 (an opaque PNG whatever the UI blended).
    std::vector<std::uint8_t> readTopDown(int width_px, int height_px);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cellsim::app::gui
