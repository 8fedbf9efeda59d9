// The window under real input: Xvfb, `cellsim gui --probe`, and xdotool's XTest pointer and key events.
// Each slider is dragged across its range and the value the engine then holds is checked against the value
// the mouse position means (ImGui 1.86's slider geometry) and against what the slider showed during the drag;
// every documented key is pressed and its effect read back from the probe.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/water_potential.hpp"
#include "render/video_writer.hpp"
#include "x_session.hpp"
#include "../si_approx.hpp"

using cellsim::test::rel;

using namespace cellsim::test;
namespace fs = std::filesystem;

namespace {

const std::string kOut = CELLSIM_TEST_OUTPUT_DIR;

bool inputToolsPresent() {
    if (haveCommand("Xvfb") && haveCommand("xdotool")) return true;
    MESSAGE("Xvfb or xdotool is not installed (bash .ci/install-packages): test skipped");
    return false;
}

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::path(kOut) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

bool loaded(const Probe& p) { return p.text("has_scene") == "1" && p.rects.count("osmotic_transport.permeability_m_Pa_s"); }

// ImGui 1.86 SliderBehaviorT, horizontal: the grab travels over the frame less 2 px padding each side and
// less the grab's own width; the mouse x maps linearly onto [0, 1] over that travel.
double sliderFraction(const Rect& r, double grab_px, double mouse_x) {
    const double padding = 2.0;
    const double usable = (r.x1 - r.x0) - 2 * padding - grab_px;
    const double start = r.x0 + padding + 0.5 * grab_px;
    return std::clamp((mouse_x - start) / usable, 0.0, 1.0);
}

// Mouse x (whole pixels, as X delivers them) for a fraction of the slider's travel.
double mouseFor(const Rect& r, double grab_px, double fraction) {
    const double padding = 2.0;
    const double usable = (r.x1 - r.x0) - 2 * padding - grab_px;
    return std::round(r.x0 + padding + 0.5 * grab_px + fraction * usable);
}

struct SliderCase {
    const char* id;          // the probe's rect id
    const char* param;       // what reaches the engine
    double lo, hi;           // the slider's span, display units
    double display_per_si;
    bool logarithmic;
    double display_step;     // the format's rounding in display units (linear sliders); log: relative 2 digits
};

}  // namespace

TEST_CASE("gui input: every water slider dragged across its range sets the engine to the value shown") {
    if (!inputToolsPresent()) return;
    XServer x(1280, 800);
    REQUIRE(x.ok());
    const fs::path dir = freshDir("gui_input_sliders");
    GuiApp app(x, dir.string(), {"--scene", "drying_cell", "--max-fps", "20"});
    Probe p;
    REQUIRE_MESSAGE(app.waitFor(loaded, 120, &p), app.logText());
    app.moveTo(300, 400);  // the pointer over the window gives it the keyboard (no window manager)
    app.press("space");    // pause: the protocol must not move the parameters while we read them
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("running") == "0"; }, 10, &p));
    const double grab = p.number("grab_min_size");
    REQUIRE(grab > 0);

    // Pi "%.0f kPa" over -1000 ... 0 kPa; Lp log "%.1e" over 1e-12 ... 1e-4; Psi_e "%.3f MPa" over -1.5 ... 0.
    const SliderCase cases[] = {
        {"osmotic_transport.osmotic_potential_Pa", "osmotic_transport.osmotic_potential_Pa", -1000, 0, 1e-3, false, 1.0},
        {"osmotic_transport.permeability_m_Pa_s", "osmotic_transport.permeability_m_Pa_s", 1e-12, 1e-4, 1.0, true, 0},
        {"osmotic_transport.external_potential_Pa", "osmotic_transport.external_potential_Pa", -1.5, 0, 1e-6, false, 1e-3},
    };
    for (const SliderCase& c : cases) {
        for (double fraction : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
            const Probe before = app.probe();
            REQUIRE(before.rects.count(c.id));
            const Rect r = before.rects.at(c.id);
            const double y = 0.5 * (r.y0 + r.y1);
            // From the far side of the slider, so each drag really moves the value.
            const double from = mouseFor(r, grab, fraction < 0.5 ? 0.9 : 0.1);
            const double to = fraction == 0.0 ? r.x0 + 1 : fraction == 1.0 ? r.x1 - 1 : mouseFor(r, grab, fraction);
            const Probe during = app.drag(from, to, y);
            const double t = sliderFraction(r, grab, to);
            double expected_display;
            double tolerance_display;
            if (c.logarithmic) {
                expected_display = std::pow(10.0, std::log10(c.lo) + t * (std::log10(c.hi) - std::log10(c.lo)));
                tolerance_display = 0.051 * expected_display;  // "%.1e": two significant digits
            } else {
                expected_display = c.lo + t * (c.hi - c.lo);
                tolerance_display = 0.5 * c.display_step + 1e-9;  // rounded to the format
            }
            const double expected_si = expected_display / c.display_per_si;
            Probe after;
            const bool reached = app.waitFor(
                [&](const Probe& q) {
                    return q.params.count(c.param) &&
                           std::abs(q.params.at(c.param) - expected_si) <= tolerance_display / c.display_per_si;
                },
                10, &after);
            INFO(c.id << " dragged to fraction " << t << " (mouse x " << to << "): expected " << expected_si
                      << ", the engine holds " << after.param(c.param) << "; shown during the drag "
                      << (during.editing.count(c.id) ? during.editing.at(c.id) : NAN) << "; note: " << after.text("note"));
            CHECK(reached);
            // What the slider showed while the button was down is exactly what the engine got.
            REQUIRE(during.editing.count(c.id));
            CHECK(after.param(c.param) == doctest::Approx(during.editing.at(c.id) / c.display_per_si).epsilon(1e-12));
        }
    }

    // The humidity slider sets Psi_e through the Kelvin relation at the temperature shown (25 °C).
    for (double fraction : {0.0, 0.3, 0.7, 0.95}) {
        const Probe before = app.probe();
        REQUIRE(before.rects.count("air_rh"));
        const Rect r = before.rects.at("air_rh");
        const double y = 0.5 * (r.y0 + r.y1);
        const double to = fraction == 0.0 ? r.x0 + 1 : mouseFor(r, grab, fraction);
        const Probe during = app.drag(mouseFor(r, grab, fraction < 0.5 ? 0.9 : 0.1), to, y);
        const double rh_percent = 95.0 + sliderFraction(r, grab, to) * 5.0;
        REQUIRE(during.editing.count("air_rh"));
        const double shown = during.editing.at("air_rh");
        CHECK(shown == doctest::Approx(rh_percent).epsilon(0.005 / 95.0 + 1e-9));  // "%.2f %%"
        const double expected = std::min(0.0, cellsim::waterPotentialFromHumidity_Pa(
                                                   shown / 100.0, cellsim::kRoomTemperature_K));
        Probe after;
        const bool reached = app.waitFor(
            [&](const Probe& q) {
                return std::abs(q.param("osmotic_transport.external_potential_Pa") - expected) <= 1e-9 * std::abs(expected) + 1e-6;
            },
            10, &after);
        INFO("RH " << shown << " % should give Psi_e " << expected << " Pa; the engine holds "
                   << after.param("osmotic_transport.external_potential_Pa"));
        CHECK(reached);
    }
    app.press("ctrl+q");
    CHECK(app.wait(30) == 0);
}

TEST_CASE("gui input: every documented key does what the shortcut list says") {
    if (!inputToolsPresent()) return;
    XServer x(1280, 800);
    REQUIRE(x.ok());
    const fs::path dir = freshDir("gui_input_keys");
    GuiApp app(x, dir.string(), {"--scene", "fresh_cell", "--max-fps", "20"});
    Probe p;
    REQUIRE_MESSAGE(app.waitFor(loaded, 120, &p), app.logText());
    app.moveTo(300, 400);
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("running") == "1"; }, 10, &p));

    // Space: pause and play.
    app.press("space");
    CHECK(app.waitFor([](const Probe& q) { return q.text("running") == "0"; }, 10, &p));
    // S: exactly one step, still paused.
    const double step = p.number("step");
    app.press("s");
    CHECK(app.waitFor([&](const Probe& q) { return q.number("step") == step + 1; }, 10, &p));
    CHECK(p.text("running") == "0");
    app.press("space");
    CHECK(app.waitFor([&](const Probe& q) { return q.text("running") == "1" && q.number("step") > step + 1; }, 20, &p));
    // R: a new run of the same scene from step 0.
    const double run = p.number("run_id");
    app.press("r");
    CHECK(app.waitFor([&](const Probe& q) { return q.number("run_id") == run + 1; }, 20, &p));
    CHECK(p.text("scene") == "fresh_cell");
    // ] and [: the next scene, and back.
    app.press("bracketright");
    CHECK(app.waitFor([](const Probe& q) { return q.text("has_scene") == "1" && q.text("scene") != "fresh_cell"; }, 60, &p));
    const std::string next = p.text("scene");
    app.press("bracketleft");
    CHECK(app.waitFor([](const Probe& q) { return q.text("scene") == "fresh_cell"; }, 60, &p));
    MESSAGE("] went from fresh_cell to " << next << ", [ came back");
    // 1-6: the colour field.
    for (int k : {2, 3, 4, 5, 6, 1}) {
        app.press(std::to_string(k));
        CHECK(app.waitFor([&](const Probe& q) { return q.number("field") == k - 1; }, 10, &p));
    }
    // Tab, L, F1: toggles, each pressed twice.
    for (const auto& [key, field] : {std::pair{"Tab", "hide_ui"}, std::pair{"l", "large_font"}, std::pair{"F1", "show_shortcuts"}}) {
        app.press(key);
        CHECK_MESSAGE(app.waitFor([&](const Probe& q) { return q.text(field) == "1"; }, 10, &p), key);
        app.press(key);
        CHECK_MESSAGE(app.waitFor([&](const Probe& q) { return q.text(field) == "0"; }, 10, &p), key);
    }
    // F12: a screenshot in the working folder.
    app.press("F12");
    const auto pngsIn = [](const fs::path& d) {
        int n = 0;
        for (const auto& e : fs::recursive_directory_iterator(d)) n += e.path().extension() == ".png";
        return n;
    };
    CHECK(app.waitFor([&](const Probe&) { return pngsIn(dir) >= 1; }, 20));
    // F9: records a video, F9 again stops; the MP4 decodes to the frames the window drew meanwhile.
    app.press("F9");
    CHECK(app.waitFor([](const Probe& q) { return q.text("recording") == "1"; }, 10, &p));
    const double first = p.number("frame");
    app.waitFrames(12);
    app.press("F9");
    CHECK(app.waitFor([](const Probe& q) { return q.text("recording") == "0"; }, 10, &p));
    const double last = p.number("frame");
    fs::path video;
    CHECK(app.waitFor(
        [&](const Probe&) {
            for (const auto& e : fs::directory_iterator(dir))
                if (e.path().extension() == ".mp4") video = e.path();
            return !video.empty();
        },
        30));
    REQUIRE(!video.empty());
    const cellsim::render::VideoInfo info = cellsim::render::probeVideo(video);
    MESSAGE("F9 video: " << info.frames << " frames " << info.width_px << "x" << info.height_px << " " << info.codec
                         << ", window frames " << first << " ... " << last);
    CHECK(info.codec == "h264");
    CHECK(info.width_px == 1280);
    CHECK(info.height_px == 800);
    // One video frame per window frame while recording: between the probe that saw it start and the one
    // that saw it stop (each probe is written after its frame, so the count may be one more at either end).
    CHECK(info.frames >= 12);
    CHECK(info.frames <= static_cast<int>(last - first) + 2);
    // Ctrl+Q: quits with status 0.
    app.press("ctrl+q");
    CHECK(app.wait(30) == 0);
}

TEST_CASE("gui input: the pointer over a tissue's cell shows that cell's numbers, over a gap none") {
    if (!inputToolsPresent()) return;
    XServer x(1280, 800);
    REQUIRE(x.ok());
    const fs::path dir = freshDir("gui_input_hover");
    GuiApp app(x, dir.string(), {"--scene", "tissue_surface_drying", "--max-fps", "20"});
    Probe p;
    const auto tissueShown = [](const Probe& q) {
        return q.text("has_scene") == "1" && q.number("cells") == 7 && q.rects.count("cell.6");
    };
    REQUIRE_MESSAGE(app.waitFor(tissueShown, 120, &p), app.logText());
    app.press("space");  // paused, so the cells stay where the probe saw them
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("running") == "0"; }, 10, &p));
    for (int c : {0, 3, 6}) {
        const Rect centre = p.rects.at("cell." + std::to_string(c));
        app.moveTo(centre.x0, centre.y0);
        CHECK_MESSAGE(app.waitFor([&](const Probe& q) { return q.number("hovered_cell") == c; }, 10, &p),
                      "cell " << c << " at " << centre.x0 << ", " << centre.y0 << ": hovered " << p.text("hovered_cell"));
    }
    // Midway between the centre cell and its first neighbour lies their shared wall and the lamella gap; off
    // the tissue altogether (the picture's top-left corner) no cell is hovered either.
    const Rect a = p.rects.at("cell.0"), b = p.rects.at("cell.1");
    app.moveTo(std::round(0.5 * (a.x0 + b.x0)), std::round(0.5 * (a.y0 + b.y0)));
    // (The two bead lines there are t_w + t_ml = 7 um apart, about 10 window pixels at this size.)
    CHECK(app.waitFor([](const Probe& q) { return q.number("hovered_cell") == -1; }, 10, &p));
    app.moveTo(std::round(a.x0), std::round(a.y0));
    REQUIRE(app.waitFor([](const Probe& q) { return q.number("hovered_cell") == 0; }, 10, &p));
    app.moveTo(10, 40);
    CHECK(app.waitFor([](const Probe& q) { return q.number("hovered_cell") == -1; }, 10, &p));
    app.press("ctrl+q");
    CHECK(app.wait(30) == 0);
}

TEST_CASE("gui input: the Press tool's buttons move the plates, and a drag presses the mouse probe into the cell") {
    if (!inputToolsPresent()) return;
    XServer x(1280, 1024);  // tall enough that the Press section is on screen without scrolling
    REQUIRE(x.ok());
    const fs::path dir = freshDir("gui_input_press");
    GuiApp app(x, dir.string(), {"--scene", "compression_fresh", "--size", "1280x1024", "--max-fps", "20"});
    Probe p;
    const auto ready = [](const Probe& q) {
        return q.text("has_scene") == "1" && q.rects.count("press.probe") && q.rects.count("press.close") &&
               q.rects.count("picture");
    };
    REQUIRE_MESSAGE(app.waitFor(ready, 120, &p), app.logText());
    const Rect picture = p.rects.at("picture");
    const double mid_y = std::round(0.5 * (picture.y0 + picture.y1));
    const double left_x = std::round(picture.x0 + 8), centre_x = std::round(0.5 * (picture.x0 + picture.x1));

    // The probe: ticked, then pressed from the picture's left edge (outside the cell) to its middle (inside).
    app.click(p.rects.at("press.probe"));
    app.moveTo(left_x, mid_y);
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("pointer_over_picture") == "1"; }, 10, &p));
    const double start_x_m = p.number("pointer_x_m");
    app.xdo("mousedown 1");
    for (int i = 1; i <= 8; ++i) app.moveTo(std::round(left_x + (centre_x - left_x) * i / 8.0), mid_y);
    const bool pressing = app.waitFor(
        [](const Probe& q) { return q.text("probe_engaged") == "1" && q.number("probe_force_N") > 0; }, 60, &p);
    const double target_x_m = p.number("pointer_x_m");
    app.xdo("mouseup 1");
    CHECK_MESSAGE(pressing, "probe engaged " << p.text("probe_engaged") << ", force " << p.text("probe_force_N"));
    // It went from where the drag began towards the pointer, and the cell's wall holds it back: the turgor
    // pushes on it (force > 0) before it reaches the pointer at the cell's middle.
    MESSAGE("probe at x = " << p.number("probe_x_m") << " m, drag from " << start_x_m << " to " << target_x_m
                            << ", force " << p.number("probe_force_N") << " N");
    CHECK(p.number("probe_x_m") > start_x_m);
    CHECK(p.number("probe_x_m") <= target_x_m);
    // Unticked: the probe leaves the cell.
    app.click(p.rects.at("press.probe"));
    CHECK(app.waitFor([](const Probe& q) { return q.text("probe_engaged") == "0"; }, 20, &p));

    // The plates: Close brings them onto the cell and the gap narrows under a growing force; Open widens it.
    app.click(p.rects.at("press.close"));
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("plates_engaged") == "1"; }, 60, &p));
    const double first_gap = p.number("plate_gap_m");
    CHECK(app.waitFor([&](const Probe& q) { return q.number("plate_gap_m") < 0.95 * first_gap && q.number("plate_force_N") > 0; },
                      120, &p));
    const double closed_gap = p.number("plate_gap_m");
    app.click(p.rects.at("press.open"));
    CHECK(app.waitFor([&](const Probe& q) { return q.number("plate_gap_m") > closed_gap * 1.02; }, 120, &p));
    MESSAGE("plates: gap " << first_gap << " m at contact, " << closed_gap << " m closed, " << p.number("plate_gap_m")
                           << " m opening");
    app.press("ctrl+q");
    CHECK(app.wait(30) == 0);
}

TEST_CASE("gui layout: nothing cut at 1280x720 and 1920x1080, normal and large font (screenshots kept)") {
    if (!inputToolsPresent()) return;
    for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
        for (const bool large : {false, true}) {
            XServer x(w, h);
            REQUIRE(x.ok());
            const std::string name = "gui_layout_" + std::to_string(w) + "x" + std::to_string(h) + (large ? "_large" : "");
            const fs::path dir = freshDir(name);
            std::vector<std::string> args = {"--scene", "drying_cell", "--size", std::to_string(w) + "x" + std::to_string(h),
                                             "--frames", "90", "--screenshot", (fs::path(kOut) / (name + ".png")).string()};
            if (large) args.push_back("--large-font");
            GuiApp app(x, dir.string(), args);
            CHECK(app.wait(240) == 0);
            const Probe p = app.probe();
            REQUIRE_MESSAGE(p.valid, app.logText());
            REQUIRE(p.rects.count("plot.last"));
            const Rect last = p.rects.at("plot.last");
            const double scroll = p.number("panel_scroll_max");
            MESSAGE(name << ": last plot ends at y = " << last.y1 << " of " << h << ", panel scrolls by " << scroll << " px");
            // Either the whole panel fits (the last plot's box, axis label included, ends on screen) or it scrolls.
            CHECK((last.y1 <= h || scroll > 0));
            CHECK(p.text("large_font") == (large ? "1" : "0"));
        }
    }
}

TEST_CASE("gui compare: two cells side by side at one simulated time, each with its own sliders, one play/pause") {
    if (!inputToolsPresent()) return;
    XServer x(1280, 800);
    REQUIRE(x.ok());
    const fs::path dir = freshDir("gui_compare");
    GuiApp app(x, dir.string(), {"--scene", "fresh_cell", "--compare", "fresh_cell", "--max-fps", "20"});
    Probe p;
    REQUIRE_MESSAGE(app.waitFor([](const Probe& q) { return loaded(q) && q.text("compare") == "1" && q.number("b_time_s") > 5e-6; },
                                120, &p),
                    app.logText());
    app.moveTo(300, 400);
    // Lp of cell (b) only: its tab, then its slider to the left end (1e-12).
    REQUIRE(p.rects.count("tab.b"));
    app.click(p.rects.at("tab.b"));
    REQUIRE(app.waitFor([](const Probe& q) { return q.text("selected_cell") == "1" && q.rects.count("b:osmotic_transport.permeability_m_Pa_s"); }, 10, &p));
    const Rect r = p.rects.at("b:osmotic_transport.permeability_m_Pa_s");
    app.drag(0.5 * (r.x0 + r.x1), r.x0 + 1, 0.5 * (r.y0 + r.y1));
    CHECK(app.waitFor([](const Probe& q) { return q.param("b:osmotic_transport.permeability_m_Pa_s") == 1e-12; }, 10, &p));
    CHECK(p.param("osmotic_transport.permeability_m_Pa_s") == rel(5e-6, 1e-12));  // (a) untouched: probe prints 17 digits
    // Both advance together: the simulated times stay within the lead the window allows (2 x 100 steps).
    for (int i = 0; i < 10; ++i) {
        app.waitFrames(5);
        const Probe q = app.probe();
        const double dt = 2e-8;  // the fresh cell's largest step
        CHECK(std::abs(q.number("time_s") - q.number("b_time_s")) <= 2 * 100 * dt + 2 * 100 * dt);
    }
    // One play/pause for both.
    app.press("space");
    CHECK(app.waitFor([](const Probe& q) { return q.text("running") == "0" && q.text("b_running") == "0"; }, 10, &p));
    app.press("space");
    CHECK(app.waitFor([](const Probe& q) { return q.text("running") == "1" && q.text("b_running") == "1"; }, 10, &p));
    // C closes the second cell.
    app.press("c");
    CHECK(app.waitFor([](const Probe& q) { return q.text("compare") == "0"; }, 10, &p));
    app.press("ctrl+q");
    CHECK(app.wait(30) == 0);
}
