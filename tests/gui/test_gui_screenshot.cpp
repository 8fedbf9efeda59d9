// The window end to end: `cellsim gui --frames 60 --screenshot` on an Xvfb server of its own, and the no-display
// message.
#include <doctest/doctest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/gui/gui_style.hpp"
#include "../si_approx.hpp"
#include "x_session.hpp"

using cellsim::test::rel;

namespace {

const std::string kBinary = CELLSIM_BINARY;
const std::string kOut = CELLSIM_TEST_OUTPUT_DIR;

int exitStatus(int system_result) { return WIFEXITED(system_result) ? WEXITSTATUS(system_result) : -1; }

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("gui: 60 frames under Xvfb with a screenshot showing the controls and the cell") {
    if (!cellsim::test::haveCommand("Xvfb")) {
        MESSAGE("Xvfb is not installed (bash .ci/install-packages): test skipped");
        return;
    }
    // A server of this test's own on a display Xvfb picks (-displayfd): other window tests run beside it.
    const cellsim::test::XServer x(1280, 800);
    REQUIRE_MESSAGE(x.ok(), "Xvfb did not start");
    const std::string png = kOut + "/gui_screenshot.png";
    const std::string log = kOut + "/gui_screenshot.log";
    std::filesystem::remove(png);
    const std::string command = "DISPLAY=" + x.display() + " timeout 300 " + kBinary +
                                " gui --frames 60 --screenshot " + png + " > " + log + " 2>&1";
    const int status = exitStatus(std::system(command.c_str()));
    INFO("command: " << command << "\noutput:\n" << readFile(log));
    REQUIRE(status == 0);

    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.c_str(), &width, &height, &channels, 3);
    REQUIRE(pixels != nullptr);
    CHECK(width == 1280);
    CHECK(height == 800);

    // The UI: the side panel (right third) is mostly the panel colour.
    long panel = 0, panel_total = 0;
    for (int y = 100; y < height; ++y)
        for (int x = width - 300; x < width; ++x, ++panel_total) {
            const unsigned char* p = pixels + 3 * (y * width + x);
            panel += p[0] == cellsim::app::gui::kPanelRgb[0] && p[1] == cellsim::app::gui::kPanelRgb[1] &&
                     p[2] == cellsim::app::gui::kPanelRgb[2];
        }
    // The cell: the dark wall band drawn as a ring in the picture area left of the panel.
    long dark = 0;
    double sum_x = 0, sum_y = 0;
    const int left = 0, right = width - 480, top = 150, bottom = height;
    for (int y = top; y < bottom; ++y)
        for (int x = left; x < right; ++x) {
            const unsigned char* p = pixels + 3 * (y * width + x);
            if (p[0] < 80 && p[1] < 80 && p[2] < 80) {
                ++dark;
                sum_x += x;
                sum_y += y;
            }
        }
    stbi_image_free(pixels);
    MESSAGE("panel-colour pixels " << panel << " of " << panel_total << ", dark wall pixels " << dark);
    CHECK(panel > panel_total / 5);
    REQUIRE(dark > 5000);
    // A ring drawn about the middle of the picture area has its dark pixels centred there.
    CHECK(sum_x / dark == rel(0.5 * (left + right), 0.25));
    CHECK(sum_y / dark == rel(0.5 * (top + bottom), 0.25));
}

TEST_CASE("gui: without a display it prints one line naming the headless commands and exits 2") {
    const std::string log = kOut + "/gui_no_display.log";
    const int status = exitStatus(std::system(
        ("env -u DISPLAY -u WAYLAND_DISPLAY timeout 30 " + kBinary + " gui > " + log + " 2>&1").c_str()));
    const std::string out = readFile(log);
    INFO(out);
    CHECK(status == 2);
    CHECK(out.find("no display") != std::string::npos);
    CHECK(out.find("cellsim run") != std::string::npos);
    CHECK(out.find("cellsim render") != std::string::npos);
    CHECK(out.find("cellsim figure3") != std::string::npos);
    CHECK(std::count(out.begin(), out.end(), '\n') == 1);
}
