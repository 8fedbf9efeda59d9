#pragma once
// Submits a DrawList to GL with three small GLSL 330 core programs (shaders/*.glsl, embedded):
// flat triangles, instanced anti-aliased discs/rings, and atlas text.
#include <unordered_map>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gl_functions.hpp"
#include "render/gl_shader.hpp"

namespace cellsim::render {

class GlPrimitiveRenderer {
public:
    explicit GlPrimitiveRenderer(const GlFunctions& gl);  // the context must be current
    ~GlPrimitiveRenderer();                                // ... here too
    GlPrimitiveRenderer(const GlPrimitiveRenderer&) = delete;
    GlPrimitiveRenderer& operator=(const GlPrimitiveRenderer&) = delete;

    // Clears the bound draw framebuffer to list.background and draws the layers in order,
    // with viewport (0, 0, width, height). Blending keeps destination alpha at 1 (opaque output).
    void draw(const DrawList& list, int width_px, int height_px);

private:
    void drawLayer(const DrawLayer& layer);
    void drawTriangles(const std::vector<FlatVertex>& vertices);
    void drawDiscs(const std::vector<DiscInstance>& discs);
    void drawText(const TextRun& run);
    GLuint textureFor(const FontAtlas& atlas);

    const GlFunctions& gl_;
    ShaderProgram flat_, disc_, text_;
    GLint flat_viewport_, disc_viewport_, text_viewport_, text_atlas_, text_colour_;
    GLuint flat_vao_ = 0, flat_vbo_ = 0;
    GLuint disc_vao_ = 0, disc_corner_vbo_ = 0, disc_instance_vbo_ = 0;
    GLuint text_vao_ = 0, text_vbo_ = 0;
    std::unordered_map<const FontAtlas*, GLuint> textures_;  // atlases live as long as the FontCache
    std::vector<float> text_scratch_;
    float viewport_[2] = {1.0f, 1.0f};
};

}  // namespace cellsim::render
