// The GL function table: loaded through the callback, and a missing entry point is reported by name.
#include <doctest/doctest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl_functions.hpp"
#include "render/osmesa_context.hpp"

using namespace cellsim::render;

namespace {

// OSMesa's loader, except that it "lacks" glBlitFramebuffer.
void* withoutBlit(const char* name) {
    if (std::strcmp(name, "glBlitFramebuffer") == 0) return nullptr;
    return OsMesaContext::getProcAddress(name);
}

}  // namespace

TEST_CASE("loadGlFunctions fills the table from OSMesa and the context is 3.3 core or newer") {
    OsMesaContext context;
    const GlFunctions gl = loadGlFunctions(&OsMesaContext::getProcAddress);
    GLint major = 0, minor = 0, profile = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    CHECK(major * 10 + minor >= 33);
    CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
}

TEST_CASE("loadGlFunctions names the functions the callback cannot find") {
    OsMesaContext context;
    CHECK_THROWS_WITH_AS(loadGlFunctions(&withoutBlit), doctest::Contains("glBlitFramebuffer"), std::runtime_error);
    CHECK_THROWS_AS(loadGlFunctions(nullptr), std::runtime_error);
}
