#include "app/fresh_end_figure.hpp"

#include "render/headless_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/side_by_side.hpp"

namespace cellsim::app {

void FreshCapture::observe(const Runner& runner) {
    if (have || !runner.protocol().fresh().valid) return;
    snapshot = runner.snapshot();
    have = true;
}

std::vector<std::filesystem::path> writeFreshEndFigure(const std::filesystem::path& out, const Snapshot& fresh,
                                                       const Snapshot& end, const render::RenderOptions& options,
                                                       bool panels) {
    render::HeadlessRenderer renderer;
    std::vector<std::filesystem::path> written;
    if (panels) {
        const render::RenderOptions shared = render::sharedPanelOptions(fresh, end, options);
        written.push_back(out / "fresh.png");
        render::writePngAtomic(written.back(), options.width_px, options.height_px, renderer.renderRGBA(fresh, shared));
        written.push_back(out / "dried.png");
        render::writePngAtomic(written.back(), options.width_px, options.height_px, renderer.renderRGBA(end, shared));
    }
    const render::RgbaImage both = render::renderSideBySide(renderer, fresh, end, options, "(a) fresh", "(b) dried");
    written.insert(written.begin(), out / "figure3.png");
    render::writePngAtomic(written.front(), both.width_px, both.height_px, both.rgba);
    return written;
}

}  // namespace cellsim::app
