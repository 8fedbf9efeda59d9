#pragma once
// Compiling and linking the GLSL 330 core programs embedded from shaders/*.glsl.
#include <string_view>

#include "render/gl_functions.hpp"

namespace cellsim::render {

// Owns one linked program. Needs the context that created it to be current when destroyed.
class ShaderProgram {
public:
    // Throws std::runtime_error with the compiler/linker log and the shader's name on failure.
    ShaderProgram(const GlFunctions& gl, std::string_view name,
                  std::string_view vertex_source, std::string_view fragment_source);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    GLuint id() const { return program_; }
    // Location of a uniform the shader must have; throws if it does not.
    GLint uniform(const char* uniform_name) const;

private:
    const GlFunctions& gl_;
    std::string_view name_;
    GLuint program_ = 0;
};

}  // namespace cellsim::render
