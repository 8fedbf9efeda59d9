#include "render/gl_functions.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace cellsim::render {

GlFunctions loadGlFunctions(GetProcAddress get_proc) {
    if (get_proc == nullptr) {
        throw std::runtime_error("loadGlFunctions: null get-proc-address callback");
    }
    GlFunctions gl;
    std::string missing;
#define CELLSIM_GL_LOAD(type, name)                                        \
    gl.name = reinterpret_cast<type>(get_proc("gl" #name));                \
    if (gl.name == nullptr) missing += " gl" #name;
    CELLSIM_GL_FUNCTIONS(CELLSIM_GL_LOAD)
#undef CELLSIM_GL_LOAD
    if (!missing.empty()) {
        throw std::runtime_error("loadGlFunctions: the context provides no" + missing);
    }
    return gl;
}

void throwOnGlError(const GlFunctions& gl, const char* where) {
    const GLenum error = gl.GetError();
    if (error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
        throw std::runtime_error(std::string(where) + ": GL error " + code);
    }
}

}  // namespace cellsim::render
