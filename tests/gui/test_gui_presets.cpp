// Every water preset clicked with the mouse on every scene that offers it (the scenes with water transport),
// under Xvfb with xdotool. Each must give a sound state: the health monitors (wall collapse included) stay
// green, and the water potential gap closes (the cell reaches its steady state instead of drying without end);
// where a preset is not offered (Dried without the dried-cell recipe) it must say so and change nothing.
// Long (every scene, each preset to steady state): ctest label `hard`; the scenes are walked in three parts, one
// test each, so that ctest -j runs them side by side.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "x_session.hpp"

using namespace cellsim::test;
namespace fs = std::filesystem;

namespace {

const std::string kOut = CELLSIM_TEST_OUTPUT_DIR;

// Scenes with water transport: the ones whose effect list names osmotic_transport.
std::vector<fs::path> scenesWithTransport() {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(CELLSIM_SCENE_DIR)) {
        if (e.path().extension() != ".toml") continue;
        std::ifstream in(e.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find("\"osmotic_transport\"") != std::string::npos) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Steady water state: |Psi_e - Psi_c| under 2 kPa, twice the scenes' own steady tolerance (steady_state
// potential_tolerance_Pa = 1e3 Pa), held over two probes half a second apart.
constexpr double kGapTolerance_Pa = 2e3;

// Part `part` (0, 1 or 2) of the walk: the scenes whose place in the sorted list leaves that remainder by 3.
void walkPresets(std::size_t part) {
    if (!haveCommand("Xvfb") || !haveCommand("xdotool")) {
        MESSAGE("Xvfb or xdotool is not installed (bash .ci/install-packages): test skipped");
        return;
    }
    XServer x(1280, 800);
    REQUIRE(x.ok());
    const auto scenes = scenesWithTransport();
    REQUIRE(scenes.size() >= 10);
    for (std::size_t i = part; i < scenes.size(); i += 3) {
        const fs::path& scene = scenes[i];
        const std::string name = scene.stem().string();
        const fs::path dir = fs::path(kOut) / ("gui_presets_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        GuiApp app(x, dir.string(), {"--scene", scene.string(), "--max-fps", "10"});
        Probe p;
        REQUIRE_MESSAGE(app.waitFor([](const Probe& q) { return q.text("has_scene") == "1" && q.rects.count("preset.dried"); },
                                    120, &p),
                        app.logText());
        app.moveTo(300, 400);
        for (const char* preset : {"preset.fresh", "preset.turgor_loss", "preset.dried"}) {
            const Probe before = app.probe();
            const double psi_before = before.params.at("osmotic_transport.external_potential_Pa");
            const double lp = before.params.at("osmotic_transport.permeability_m_Pa_s");
            app.click(before.rects.at(preset));
            Probe now;
            app.waitFrames(5);
            now = app.probe();
            INFO(name << " " << std::string(preset) << ": notice '" << now.text("notice") << "', note '" << now.text("note") << "'");
            if (now.text("notice").find("not offered") != std::string::npos) {
                // Refused: says why, and nothing changed.
                CHECK(std::string(preset) == "preset.dried");
                CHECK(now.params.at("osmotic_transport.external_potential_Pa") == psi_before);
                MESSAGE(name << ": Dried refused: " << now.text("notice"));
                continue;
            }
            // Runs until the water potential gap has closed (or the scene has no permeability to close it).
            bool steady = false;
            for (int tries = 0; tries < 2400 && !steady && app.running(); ++tries) {  // up to ~4 min per preset
                app.waitFor([](const Probe&) { return false; }, 0.1);
                now = app.probe();
                if (now.text("healthy") != "1") break;
                steady = (lp == 0 || std::abs(now.number("potential_gap_Pa")) < kGapTolerance_Pa) &&
                         now.number("time_s") > before.number("time_s") + 20e-6;
            }
            INFO("t = " << now.number("time_s") << " s, gap " << now.number("potential_gap_Pa") << " Pa, X/X0 "
                        << now.number("moisture_ratio") << ", health: " << now.text("health_message"));
            CHECK(now.text("healthy") == "1");
            CHECK(steady);
            MESSAGE(name << " " << std::string(preset) << ": t " << now.number("time_s") << " s, X/X0 " << now.number("moisture_ratio")
                         << ", turgor " << now.number("turgor_Pa") << " Pa, gap " << now.number("potential_gap_Pa")
                         << " Pa, healthy " << now.text("healthy"));
            if (now.text("healthy") != "1") break;
        }
        app.press("ctrl+q");
        CHECK(app.wait(30) == 0);
    }
}

}  // namespace

TEST_CASE("gui presets: every water preset on every scene that offers it gives a sound state (scenes 1, 4, 7, ...)") {
    walkPresets(0);
}
TEST_CASE("gui presets: every water preset on every scene that offers it gives a sound state (scenes 2, 5, 8, ...)") {
    walkPresets(1);
}
TEST_CASE("gui presets: every water preset on every scene that offers it gives a sound state (scenes 3, 6, 9, ...)") {
    walkPresets(2);
}
