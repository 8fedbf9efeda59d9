#include "render/png_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <stb/stb_image_write.h>  // implementation: libstb (pkg-config stb)

namespace cellsim::render {
namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    static std::atomic<unsigned> counter{0};
    return path.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

std::vector<std::uint8_t> encodePng(int width_px, int height_px, const std::vector<std::uint8_t>& rgba) {
    if (width_px <= 0 || height_px <= 0 ||
        rgba.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4) {
        throw std::invalid_argument("encodePng: " + std::to_string(rgba.size()) + " bytes for a " +
                                    std::to_string(width_px) + " x " + std::to_string(height_px) + " RGBA image");
    }
    std::vector<std::uint8_t> png;
    if (!stbi_write_png_to_func(appendBytes, &png, width_px, height_px, 4, rgba.data(), width_px * 4)) {
        throw std::runtime_error("encodePng: stb_image_write failed");
    }
    return png;
}

void writePngAtomic(const std::filesystem::path& path, int width_px, int height_px,
                    const std::vector<std::uint8_t>& rgba) {
    std::vector<std::uint8_t> png;
    try {
        png = encodePng(width_px, height_px, rgba);
    } catch (const std::exception& e) {
        throw std::runtime_error("writePngAtomic '" + path.string() + "': " + e.what());
    }
    const std::filesystem::path temporary = temporaryPathFor(path);
    auto fail = [&](const char* what) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw std::runtime_error("writePngAtomic '" + path.string() + "': " + what + ": " + reason);
    };
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) fail("cannot create temporary file");
    const bool written = std::fwrite(png.data(), 1, png.size(), file) == png.size();
    const bool closed = std::fclose(file) == 0;
    if (!written || !closed) fail("cannot write");
    if (std::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot rename into place");
}

}  // namespace cellsim::render
