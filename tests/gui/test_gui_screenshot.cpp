// The window end to end: `cellsim gui --frames 60 --screenshot` under Xvfb, and the no-display message.
using cellsim::test::rel;
#include <doctest/doctest.h>
using cellsim::test::rel;
#include <stb/stb_image.h>
using cellsim::test::rel;
#include <sys/wait.h>
using cellsim::test::rel;

using cellsim::test::rel;
#include <algorithm>
using cellsim::test::rel;
#include <cstdlib>
using cellsim::test::rel;
#include <filesystem>
using cellsim::test::rel;
#include <fstream>
using cellsim::test::rel;
#include <sstream>
using cellsim::test::rel;
#include <string>
using cellsim::test::rel;

using cellsim::test::rel;
#include "app/gui/gui_style.hpp"
using cellsim::test::rel;
#include "../si_approx.hpp"
using cellsim::test::rel;

using cellsim::test::rel;
namespace {
using cellsim::test::rel;

using cellsim::test::rel;
const std::string kBinary = CELLSIM_BINARY;
using cellsim::test::rel;
const std::string kOut = CELLSIM_TEST_OUTPUT_DIR;
using cellsim::test::rel;

using cellsim::test::rel;
int exitStatus(int system_result) { return WIFEXITED(system_result) ? WEXITSTATUS(system_result) : -1; }
using cellsim::test::rel;

using cellsim::test::rel;
std::string readFile(const std::string& path) {
using cellsim::test::rel;
    std::ifstream in(path);
using cellsim::test::rel;
    std::stringstream s;
using cellsim::test::rel;
    s << in.rdbuf();
using cellsim::test::rel;
    return s.str();
using cellsim::test::rel;
}
using cellsim::test::rel;

using cellsim::test::rel;
}  // namespace
using cellsim::test::rel;

using cellsim::test::rel;
TEST_CASE("gui: 60 frames under Xvfb with a screenshot showing the controls and the cell") {
using cellsim::test::rel;
    if (exitStatus(std::system("command -v xvfb-run > /dev/null 2>&1")) != 0) {
using cellsim::test::rel;
        MESSAGE("xvfb-run is not installed (apt-get install xvfb xauth): test skipped");
using cellsim::test::rel;
        return;
using cellsim::test::rel;
    }
using cellsim::test::rel;
    const std::string png = kOut + "/gui_screenshot.png";
using cellsim::test::rel;
    const std::string log = kOut + "/gui_screenshot.log";
using cellsim::test::rel;
    std::filesystem::remove(png);
using cellsim::test::rel;
    const std::string command = "timeout 300 xvfb-run -a -s \"-screen 0 1280x800x24\" " + kBinary +
using cellsim::test::rel;
                                " gui --frames 60 --screenshot " + png + " > " + log + " 2>&1";
using cellsim::test::rel;
    const int status = exitStatus(std::system(command.c_str()));
using cellsim::test::rel;
    INFO("command: " << command << "\noutput:\n" << readFile(log));
using cellsim::test::rel;
    REQUIRE(status == 0);
using cellsim::test::rel;

using cellsim::test::rel;
    int width = 0, height = 0, channels = 0;
using cellsim::test::rel;
    unsigned char* pixels = stbi_load(png.c_str(), &width, &height, &channels, 3);
using cellsim::test::rel;
    REQUIRE(pixels != nullptr);
using cellsim::test::rel;
    CHECK(width == 1280);
using cellsim::test::rel;
    CHECK(height == 800);
using cellsim::test::rel;

using cellsim::test::rel;
    // The UI: the side panel (right third) is mostly the panel colour.
using cellsim::test::rel;
    long panel = 0, panel_total = 0;
using cellsim::test::rel;
    for (int y = 100; y < height; ++y)
using cellsim::test::rel;
        for (int x = width - 300; x < width; ++x, ++panel_total) {
using cellsim::test::rel;
            const unsigned char* p = pixels + 3 * (y * width + x);
using cellsim::test::rel;
            panel += p[0] == cellsim::app::gui::kPanelRgb[0] && p[1] == cellsim::app::gui::kPanelRgb[1] &&
using cellsim::test::rel;
                     p[2] == cellsim::app::gui::kPanelRgb[2];
using cellsim::test::rel;
        }
using cellsim::test::rel;
    // The cell: the dark wall band drawn as a ring in the picture area left of the panel.
using cellsim::test::rel;
    long dark = 0;
using cellsim::test::rel;
    double sum_x = 0, sum_y = 0;
using cellsim::test::rel;
    const int left = 0, right = width - 480, top = 150, bottom = height;
using cellsim::test::rel;
    for (int y = top; y < bottom; ++y)
using cellsim::test::rel;
        for (int x = left; x < right; ++x) {
using cellsim::test::rel;
            const unsigned char* p = pixels + 3 * (y * width + x);
using cellsim::test::rel;
            if (p[0] < 80 && p[1] < 80 && p[2] < 80) {
using cellsim::test::rel;
                ++dark;
using cellsim::test::rel;
                sum_x += x;
using cellsim::test::rel;
                sum_y += y;
using cellsim::test::rel;
            }
using cellsim::test::rel;
        }
using cellsim::test::rel;
    stbi_image_free(pixels);
using cellsim::test::rel;
    MESSAGE("panel-colour pixels " << panel << " of " << panel_total << ", dark wall pixels " << dark);
using cellsim::test::rel;
    CHECK(panel > panel_total / 5);
using cellsim::test::rel;
    REQUIRE(dark > 5000);
using cellsim::test::rel;
    // A ring drawn about the middle of the picture area has its dark pixels centred there.
using cellsim::test::rel;
    CHECK(sum_x / dark == rel(0.5 * (left + right), 0.25));
using cellsim::test::rel;
    CHECK(sum_y / dark == rel(0.5 * (top + bottom), 0.25));
using cellsim::test::rel;
}
using cellsim::test::rel;

using cellsim::test::rel;
TEST_CASE("gui: without a display it prints one line naming the headless commands and exits 2") {
using cellsim::test::rel;
    const std::string log = kOut + "/gui_no_display.log";
using cellsim::test::rel;
    const int status = exitStatus(std::system(
using cellsim::test::rel;
        ("env -u DISPLAY -u WAYLAND_DISPLAY timeout 30 " + kBinary + " gui > " + log + " 2>&1").c_str()));
using cellsim::test::rel;
    const std::string out = readFile(log);
using cellsim::test::rel;
    INFO(out);
using cellsim::test::rel;
    CHECK(status == 2);
using cellsim::test::rel;
    CHECK(out.find("no display") != std::string::npos);
using cellsim::test::rel;
    CHECK(out.find("cellsim run") != std::string::npos);
using cellsim::test::rel;
    CHECK(out.find("cellsim render") != std::string::npos);
using cellsim::test::rel;
    CHECK(out.find("cellsim figure3") != std::string::npos);
using cellsim::test::rel;
    CHECK(std::count(out.begin(), out.end(), '\n') == 1);
using cellsim::test::rel;
}
using cellsim::test::rel;
