#pragma once
// A headless OpenGL 3.3+ core context from OSMesa (llvmpipe: no GPU, no display needed).
// Kept apart from GL code because GL/osmesa.h brings GL/gl.h, which must not meet GL/glcorearb.h.
#include <memory>

namespace cellsim::render {

class OsMesaContext {
public:
    OsMesaContext();   // throws std::runtime_error if OSMesa cannot give a 3.3 core context
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    // Makes the context current on the calling thread. Drawing goes to framebuffer objects,
    // so the context's own buffer is a token 16 x 16.
    void makeCurrent();

    // For loadGlFunctions: OSMesaGetProcAddress with the void* signature.
    static void* getProcAddress(const char* name);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cellsim::render
