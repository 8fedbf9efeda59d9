#include "render/png_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <png.h>                  // libpng (pkg-config libpng)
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

namespace {

void libpngWrite(png_structp png, png_bytep data, png_size_t size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + size);
}

void libpngError(png_structp png, png_const_charp message) {
    *static_cast<std::string*>(png_get_error_ptr(png)) = message;
    png_longjmp(png, 1);
}

void libpngWarning(png_structp, png_const_charp) {}

// libpng: the frames are opaque, so the alpha byte is dropped (RGB, a quarter less to compress); the "up"
// filter (each row less the one above) and zlib level 3 keep the flat background and the colour bands cheap
// to compress, several times faster than stb's encoder at a similar size.
std::vector<std::uint8_t> encodeWithLibpng(int width_px, int height_px, const std::vector<std::uint8_t>& rgba) {
    std::vector<std::uint8_t> out;
    out.reserve(static_cast<std::size_t>(width_px) * height_px / 4);
    std::string error;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, libpngError, libpngWarning);
    if (!png) throw std::runtime_error("encodePng: libpng: out of memory");
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        throw std::runtime_error("encodePng: libpng: " + (error.empty() ? std::string("out of memory") : error));
    }
    png_set_write_fn(png, &out, libpngWrite, nullptr);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width_px), static_cast<png_uint_32>(height_px), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);  // the input rows are RGBA: skip every fourth byte
    for (int y = 0; y < height_px; ++y)
        png_write_row(png, const_cast<png_bytep>(rgba.data() + static_cast<std::size_t>(y) * width_px * 4));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

}  // namespace

std::vector<std::uint8_t> encodePng(int width_px, int height_px, const std::vector<std::uint8_t>& rgba,
                                    PngEncoder encoder) {
    if (width_px <= 0 || height_px <= 0 ||
        rgba.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4) {
        throw std::invalid_argument("encodePng: " + std::to_string(rgba.size()) + " bytes for a " +
                                    std::to_string(width_px) + " x " + std::to_string(height_px) + " RGBA image");
    }
    if (encoder == PngEncoder::Libpng) return encodeWithLibpng(width_px, height_px, rgba);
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
