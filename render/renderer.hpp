#pragma once
// cellsim::render::Renderer: draws a Snapshot into the current GL framebuffer.
// For a GLFW window (the headless path is HeadlessRenderer, which wraps this):
//
//   ... create a 3.3 core window, make it current ...
//   cellsim::render::Renderer renderer(
//       [](const char* n) -> void* { return reinterpret_cast<void*>(glfwGetProcAddress(n)); });
//   options.width_px = framebuffer_width; options.height_px = framebuffer_height;
//   renderer.draw(snapshot, options);   // then draw the UI on top and swap
//
// Construct, draw and destroy with the same context current, on the thread that owns it.
// Including this header pulls in no GL header.
#include <memory>
#include <string>

#include "engine/snapshot.hpp"
#include "render/get_proc_address.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

class Renderer {
public:
    // Loads the GL functions through get_proc and compiles the shaders.
    // Throws std::runtime_error if a function is missing or a shader fails.
    explicit Renderer(GetProcAddress get_proc);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Clears and draws into the bound draw framebuffer with viewport (0, 0, width_px, height_px).
    void draw(const Snapshot& snapshot, const RenderOptions& options);

    std::string glVersion() const;   // e.g. "4.5 (Core Profile) Mesa 22.3.6"
    std::string glRenderer() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cellsim::render
