#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace cellsim::render {

struct OsMesaContext::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer = std::vector<unsigned char>(16 * 16 * 4);
};

OsMesaContext::OsMesaContext() : impl_(std::make_unique<Impl>()) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 0,
                              OSMESA_STENCIL_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (impl_->context == nullptr) {
        throw std::runtime_error("OsMesaContext: OSMesaCreateContextAttribs gave no 3.3 core context");
    }
    makeCurrent();
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(impl_->context); }

void OsMesaContext::makeCurrent() {
    if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
        throw std::runtime_error("OsMesaContext: OSMesaMakeCurrent failed");
    }
}

void* OsMesaContext::getProcAddress(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace cellsim::render
