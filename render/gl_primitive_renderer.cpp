#include "render/gl_primitive_renderer.hpp"

#include <cstddef>

#include "embedded_resources.hpp"

namespace cellsim::render {
namespace {

const void* byteOffset(std::size_t offset) { return reinterpret_cast<const void*>(offset); }

}  // namespace

GlPrimitiveRenderer::GlPrimitiveRenderer(const GlFunctions& gl)
    : gl_(gl),
      flat_(gl, "flat", embedded::flat_vert_glsl, embedded::flat_frag_glsl),
      disc_(gl, "disc", embedded::disc_vert_glsl, embedded::disc_frag_glsl),
      text_(gl, "text", embedded::text_vert_glsl, embedded::text_frag_glsl),
      flat_viewport_(flat_.uniform("u_viewport_px")),
      disc_viewport_(disc_.uniform("u_viewport_px")),
      text_viewport_(text_.uniform("u_viewport_px")),
      text_atlas_(text_.uniform("u_atlas")),
      text_colour_(text_.uniform("u_colour")) {
    // Flat triangles: position (2 floats), colour (4 floats) and the segment's edge offsets (4 floats) per vertex.
    gl.GenVertexArrays(1, &flat_vao_);
    gl.GenBuffers(1, &flat_vbo_);
    gl.BindVertexArray(flat_vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, flat_vbo_);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), byteOffset(offsetof(FlatVertex, x_px)));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), byteOffset(offsetof(FlatVertex, colour)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), byteOffset(offsetof(FlatVertex, across_px)));

    // Discs: a static unit-square strip, and per-instance centre/radii + colour.
    static const float corners[8] = {-1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f};
    gl.GenVertexArrays(1, &disc_vao_);
    gl.GenBuffers(1, &disc_corner_vbo_);
    gl.GenBuffers(1, &disc_instance_vbo_);
    gl.BindVertexArray(disc_vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, disc_corner_vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), byteOffset(0));
    gl.BindBuffer(GL_ARRAY_BUFFER, disc_instance_vbo_);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(DiscInstance), byteOffset(offsetof(DiscInstance, x_px)));
    gl.VertexAttribDivisor(1, 1);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(DiscInstance), byteOffset(offsetof(DiscInstance, colour)));
    gl.VertexAttribDivisor(2, 1);

    // Text: position (2) + texture coordinate (2) per vertex.
    gl.GenVertexArrays(1, &text_vao_);
    gl.GenBuffers(1, &text_vbo_);
    gl.BindVertexArray(text_vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, text_vbo_);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), byteOffset(0));
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), byteOffset(2 * sizeof(float)));

    gl.BindVertexArray(0);
    throwOnGlError(gl, "GlPrimitiveRenderer setup");
}

GlPrimitiveRenderer::~GlPrimitiveRenderer() {
    for (const auto& [atlas, texture] : textures_) gl_.DeleteTextures(1, &texture);
    const GLuint buffers[] = {flat_vbo_, disc_corner_vbo_, disc_instance_vbo_, text_vbo_};
    gl_.DeleteBuffers(4, buffers);
    const GLuint arrays[] = {flat_vao_, disc_vao_, text_vao_};
    gl_.DeleteVertexArrays(3, arrays);
}

void GlPrimitiveRenderer::draw(const DrawList& list, int width_px, int height_px) {
    viewport_[0] = static_cast<float>(width_px);
    viewport_[1] = static_cast<float>(height_px);
    gl_.Viewport(0, 0, width_px, height_px);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_CULL_FACE);
    gl_.Disable(GL_SCISSOR_TEST);
    const Rgb bg = list.background.toFloat();
    gl_.ClearColor(bg.r, bg.g, bg.b, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    gl_.Enable(GL_BLEND);
    // Colour: ordinary "over"; alpha: dst stays 1 because the background alpha is 1 (opaque PNGs).
    gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    drawLayer(list.fluid);
    drawLayer(list.wall);
    drawLayer(list.overlay);
    gl_.BindVertexArray(0);
    gl_.UseProgram(0);
}

void GlPrimitiveRenderer::drawLayer(const DrawLayer& layer) {
    drawTriangles(layer.triangles);
    drawDiscs(layer.discs);
    for (const TextRun& run : layer.text) drawText(run);
}

void GlPrimitiveRenderer::drawTriangles(const std::vector<FlatVertex>& vertices) {
    if (vertices.empty()) return;
    gl_.UseProgram(flat_.id());
    gl_.Uniform2f(flat_viewport_, viewport_[0], viewport_[1]);
    gl_.BindVertexArray(flat_vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, flat_vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(FlatVertex)), vertices.data(),
                   GL_STREAM_DRAW);
    gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

void GlPrimitiveRenderer::drawDiscs(const std::vector<DiscInstance>& discs) {
    if (discs.empty()) return;
    gl_.UseProgram(disc_.id());
    gl_.Uniform2f(disc_viewport_, viewport_[0], viewport_[1]);
    gl_.BindVertexArray(disc_vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, disc_instance_vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(discs.size() * sizeof(DiscInstance)), discs.data(),
                   GL_STREAM_DRAW);
    gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(discs.size()));
}

void GlPrimitiveRenderer::drawText(const TextRun& run) {
    if (run.quads.empty() || run.atlas == nullptr) return;
    text_scratch_.clear();
    for (const GlyphQuad& q : run.quads) {
        const float corners[6][4] = {{q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y0, q.u1, q.v0}, {q.x1, q.y1, q.u1, q.v1},
                                     {q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y1, q.u1, q.v1}, {q.x0, q.y1, q.u0, q.v1}};
        for (const auto& c : corners) text_scratch_.insert(text_scratch_.end(), c, c + 4);
    }
    gl_.UseProgram(text_.id());
    gl_.Uniform2f(text_viewport_, viewport_[0], viewport_[1]);
    gl_.Uniform1i(text_atlas_, 0);
    gl_.Uniform4f(text_colour_, run.colour.r, run.colour.g, run.colour.b, run.colour.a);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, textureFor(*run.atlas));
    gl_.BindVertexArray(text_vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, text_vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(text_scratch_.size() * sizeof(float)),
                   text_scratch_.data(), GL_STREAM_DRAW);
    gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(text_scratch_.size() / 4));
}

GLuint GlPrimitiveRenderer::textureFor(const FontAtlas& atlas) {
    if (auto it = textures_.find(&atlas); it != textures_.end()) return it->second;
    GLuint texture = 0;
    gl_.GenTextures(1, &texture);
    gl_.BindTexture(GL_TEXTURE_2D, texture);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of single bytes
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.atlasWidth(), atlas.atlasHeight(), 0, GL_RED, GL_UNSIGNED_BYTE,
                   atlas.coverage().data());
    // Texels map 1:1 to pixels, so filtering hardly matters; linear is safe if a quad is off by a fraction.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    textures_.emplace(&atlas, texture);
    return texture;
}

}  // namespace cellsim::render
