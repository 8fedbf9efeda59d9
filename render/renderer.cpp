#include "render/renderer.hpp"

#include "render/font_atlas.hpp"
#include "render/frame_builder.hpp"
#include "render/gl_functions.hpp"
#include "render/gl_primitive_renderer.hpp"

namespace cellsim::render {
namespace {

std::string glString(const GlFunctions& gl, GLenum name) {
    const GLubyte* text = gl.GetString(name);
    return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

struct Renderer::Impl {
    explicit Impl(GetProcAddress get_proc) : gl(loadGlFunctions(get_proc)), primitives(gl) {}
    GlFunctions gl;                  // first: primitives keeps a reference to it
    FontCache fonts;                 // before primitives: its atlases key primitives' textures
    GlPrimitiveRenderer primitives;
};

Renderer::Renderer(GetProcAddress get_proc) : impl_(std::make_unique<Impl>(get_proc)) {}

Renderer::~Renderer() = default;

void Renderer::draw(const Snapshot& snapshot, const RenderOptions& options) {
    const DrawList list = buildDrawList(snapshot, options, impl_->fonts);
    impl_->primitives.draw(list, options.width_px, options.height_px);
}

std::string Renderer::glVersion() const { return glString(impl_->gl, GL_VERSION); }
std::string Renderer::glRenderer() const { return glString(impl_->gl, GL_RENDERER); }

}  // namespace cellsim::render
