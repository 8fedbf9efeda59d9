#include "render/gl_shader.hpp"

#include <stdexcept>
#include <string>

namespace cellsim::render {
namespace {

GLuint compile(const GlFunctions& gl, GLenum stage, std::string_view name, std::string_view source) {
    const GLuint shader = gl.CreateShader(stage);
    const GLchar* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    gl.ShaderSource(shader, 1, &text, &length);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[4096] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        gl.DeleteShader(shader);
        throw std::runtime_error("shader '" + std::string(name) +
                                 (stage == GL_VERTEX_SHADER ? "' (vertex)" : "' (fragment)") +
                                 " does not compile:\n" + log);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, std::string_view name,
                             std::string_view vertex_source, std::string_view fragment_source)
    : gl_(gl), name_(name) {
    const GLuint vertex = compile(gl, GL_VERTEX_SHADER, name, vertex_source);
    GLuint fragment = 0;
    try {
        fragment = compile(gl, GL_FRAGMENT_SHADER, name, fragment_source);
    } catch (...) {
        gl.DeleteShader(vertex);
        throw;
    }
    program_ = gl.CreateProgram();
    gl.AttachShader(program_, vertex);
    gl.AttachShader(program_, fragment);
    gl.LinkProgram(program_);
    gl.DeleteShader(vertex);    // flagged for deletion; freed with the program
    gl.DeleteShader(fragment);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[4096] = {};
        gl.GetProgramInfoLog(program_, sizeof log, nullptr, log);
        gl.DeleteProgram(program_);
        throw std::runtime_error("shader program '" + std::string(name) + "' does not link:\n" + log);
    }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(program_); }

GLint ShaderProgram::uniform(const char* uniform_name) const {
    const GLint location = gl_.GetUniformLocation(program_, uniform_name);
    if (location < 0) {
        throw std::runtime_error("shader program '" + std::string(name_) + "' has no uniform " +
                                 uniform_name);
    }
    return location;
}

}  // namespace cellsim::render
