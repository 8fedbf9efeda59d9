#include "app/gui/gui_app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <thread>

#include "app/engine_thread/engine_thread.hpp"
#include "app/gui/cell_hover.hpp"
#include "app/gui/controls_panel.hpp"
#include "app/gui/gui_actions.hpp"
#include "app/gui/gui_command.hpp"
#include "app/gui/gui_style.hpp"
#include "app/gui/menu_bar.hpp"
#include "app/gui/plots_panel.hpp"
#include "app/gui/press_tool.hpp"
#include "app/gui/reference_curves.hpp"
#include "app/gui/scene_catalog.hpp"
#include "app/gui/shortcuts.hpp"
#include "app/gui/status_strip.hpp"
#include "app/gui/ui_probe.hpp"
#include "app/gui/view_target.hpp"
#include "app/gui/window_capture.hpp"
#include "app/scene_paths.hpp"
#include "render/png_writer.hpp"
#include "render/renderer.hpp"
#include "render/video_writer.hpp"
#include "render/view_transform.hpp"

namespace cellsim::app::gui {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr float kPanelWidthPx = 460.0f;     // side panel at the normal font; scales with the font
constexpr float kMinPlotHeightPx = 100.0f;  // below this a plot's labels collide; the panel scrolls instead
constexpr double kFirstFrameTimeout_s = 60.0;  // --frames: give up waiting for the scene to load

void* glProc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

// Multisampling of the cell picture: 4 on a GPU, where it is free; none on a software rasteriser
// (llvmpipe), where 4 samples cost about a third of a core at 1280 x 800 and that core is the engine's.
int chooseSamples(int requested, const render::Renderer& renderer) {
    if (requested >= 0) return requested;
    const std::string name = renderer.glRenderer();
    const bool software = name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
                          name.find("swrast") != std::string::npos;
    return software ? 0 : 4;
}

std::string timestamp() {
    char text[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", std::localtime(&t));
    return text;
}

struct Rect {
    float x = 0, y = 0, w = 0, h = 0;  // ImGui coordinates: origin top left, y down
};

// Everything that lives while the window is open. Members are destroyed in reverse order, the GL ones while
// the context is still current.
class Session {
public:
    Session(GLFWwindow* window, const GuiOptions& options)
        : window_(window), options_(options), engine_(options.scene_path, Speed{}, true, options.accuracy_preset), scenes_(listSceneFiles()),
          references_(loadReferenceCurves(referenceDirectory())),
          actions_(engine_, scenes_, ui_), renderer_(glProc),
          view_(glProc, chooseSamples(options.msaa_samples, renderer_)), capture_(glProc) {
        ui_.large_font = options.large_font;
        if (!options.compare_scene_path.empty()) openCompare(options.compare_scene_path);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // fixed layout: nothing to remember, no imgui.ini in the class folder
        fonts_ = loadFonts();
        applyStyle(fonts_, ui_.large_font);
        style_large_ = ui_.large_font;
        ImGui_ImplGlfw_InitForOpenGL(window_, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
        // Our key callback first records the press for the shortcuts, then hands it on to ImGui's.
        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
            ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
            if (action != GLFW_RELEASE)
                static_cast<Session*>(glfwGetWindowUserPointer(w))
                    ->key_presses_.push_back({key, mods, action == GLFW_REPEAT});
        });
    }
    ~Session() {
        glfwSetKeyCallback(window_, nullptr);
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    int run();

private:
    // Compare mode: a second engine (its own scene, sliders and plots), shown beside the first at the same
    // scale and simulated time; Space, S and R act on both.
    void openCompare(const std::string& scene_path);
    void closeCompare();
    bool comparing() const { return engine_b_ != nullptr; }
    void syncTimes();

    void drawFrame(const EngineFrame& f);
    Rect drawUi(const EngineFrame& f);
    void drawCell(const EngineFrame& f, const Rect& rect, int fb_w, int fb_h);
    // press: this picture is cell (a)'s, where the mouse probe of the Press tool acts.
    void drawOneCell(const EngineFrame& f, UiState& ui, const Rect& rect, double half_extent_m, const char* label, bool press,
                     int fb_w, int fb_h);
    void saveOutputs(const EngineFrame& f, int fb_w, int fb_h);
    void toggleRecording(const EngineFrame& f);
    void updateRates(const EngineFrame& f);

    GLFWwindow* window_;
    GuiOptions options_;
    EngineThread engine_;
    SceneCatalog scenes_;
    std::vector<ReferenceCurve> references_;
    UiState ui_;
    GuiActions actions_;
    PressTool press_;  // plates and mouse probe (docs/compression.md); in compare mode it presses cell (a)
    std::unique_ptr<EngineThread> engine_b_;
    UiState ui_b_;
    std::unique_ptr<GuiActions> actions_b_;
    int selected_cell_ = 0;  // compare mode: the controls act on cell 0 (a) or 1 (b)
    render::Renderer renderer_;
    ViewTarget view_;
    WindowCapture capture_;
    render::PngWriterQueue png_queue_{4};
    Fonts fonts_;
    bool style_large_ = false;

    bool recording_ = false;
    fs::path record_path_;
    std::unique_ptr<render::VideoWriterQueue> video_;
    int record_size_[2] = {0, 0};
    int recorded_frames_ = 0;
    bool check_png_errors_ = false;
    std::string window_title_;
    std::uint64_t drawn_serial_ = 0;  // the engine frame drawn last
    std::uint64_t drawn_serial_b_ = 0;
    std::vector<KeyPress> key_presses_;  // since the last frame (GLFW callback, main thread)

    // Rates: UI frames per second over half-second windows; engine steps per second over the whole run.
    Clock::time_point fps_since_ = Clock::now();
    int fps_frames_ = 0;
    double fps_ = 0;
    std::uint64_t rate_run_id_ = 0, rate_start_step_ = 0, rate_last_step_ = 0;
    Clock::time_point rate_start_{}, rate_last_{};
};

Rect Session::drawUi(const EngineFrame& f) {
    const ImGuiIO& io = ImGui::GetIO();
    const float width = io.DisplaySize.x, height = io.DisplaySize.y;
    if (ui_.hide_ui) return {0, 0, width, height};

    const float menu_h = drawMenuBar(f, actions_, recording_, comparing());
    const float scale = fontPixels(ui_.large_font) / fontPixels(false);
    const float panel_w = std::min(0.5f * width, kPanelWidthPx * scale);
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;

    ImGui::SetNextWindowPos(ImVec2(width - panel_w, menu_h));
    ImGui::SetNextWindowSize(ImVec2(panel_w, height - menu_h));
    if (ImGui::Begin("Controls", nullptr, fixed)) {
        const EngineFrame* shown = &f;
        GuiActions* acting = &actions_;
        if (comparing()) {
            // One tab per cell: the controls and plots below belong to the cell picked here.
            if (ImGui::BeginTabBar("cells")) {
                if (ImGui::BeginTabItem("(a) left cell")) {
                    selected_cell_ = 0;
                    ImGui::EndTabItem();
                }
                ui_.item_rects["tab.a"] = lastItemRect();
                if (ImGui::BeginTabItem("(b) right cell")) {
                    selected_cell_ = 1;
                    ImGui::EndTabItem();
                }
                ui_.item_rects["tab.b"] = lastItemRect();
                ImGui::EndTabBar();
            }
            if (selected_cell_ == 1) {
                shown = &engine_b_->frame();
                acting = actions_b_.get();
            }
        }
        ui_b_.item_rects.clear();
        // What the picture looks like (field, colour lock, speed, temperature) is the window's, for both cells.
        const auto shareView = [](const UiState& from, UiState& to) {
            to.field = from.field;
            to.colour_locked = from.colour_locked;
            to.locked_field = from.locked_field;
            to.locked_min_si = from.locked_min_si;
            to.locked_max_si = from.locked_max_si;
            to.speed = from.speed;
            to.temperature_K = from.temperature_K;
            to.large_font = from.large_font;
        };
        if (acting != &actions_) shareView(ui_, ui_b_);
        drawControls(*shown, *acting);
        if (acting == &actions_) press_.draw(f, actions_, kMinPlotHeightPx * scale);
        if (acting != &actions_) {
            shareView(ui_b_, ui_);
            // The probe reads cell (b)'s controls with a "b:" prefix; notices show in the window's line.
            for (const auto& [id, r] : ui_b_.item_rects) ui_.item_rects["b:" + id] = r;
        }
        ImGui::Spacing();
        ImGui::TextUnformatted("Live plots");
        ImGui::Separator();
        drawPlots(*shown, references_, kMinPlotHeightPx * scale);
        ui_.item_rects["plot.last"] = lastItemRect();  // for the layout test: the last plot's box
        ui_.panel_scroll_max_px = ImGui::GetScrollMaxY();
    }
    ImGui::End();

    // The status strip sizes itself to its contents (height 0 = fit), the cell takes the rest.
    float status_h = 0;
    ImGui::SetNextWindowPos(ImVec2(0, menu_h));
    ImGui::SetNextWindowSize(ImVec2(width - panel_w, 0));
    if (ImGui::Begin("Status", nullptr, fixed | ImGuiWindowFlags_NoScrollbar)) {
        drawStatus(f, fps_, recording_, recorded_frames_);
        status_h = ImGui::GetWindowHeight();
    }
    ImGui::End();
    const Rect cell{0, menu_h + status_h, width - panel_w, height - menu_h - status_h};

    if (!f.has_scene) {  // say why there is no cell, in the place of the cell
        ImGui::SetNextWindowPos(ImVec2(cell.x + cell.w * 0.5f, cell.y + cell.h * 0.4f), ImGuiCond_Always,
                                ImVec2(0.5f, 0.5f));
        ImGui::SetNextWindowSize(ImVec2(cell.w * 0.8f, 0));
        ImGui::Begin("No scene", nullptr, fixed | ImGuiWindowFlags_NoBackground);
        if (f.serial == 0) {
            ImGui::TextWrapped("Loading %s ...", options_.scene_path.c_str());
        } else {
            ImGui::PushStyleColor(ImGuiCol_Text, kFailedColour);
            ImGui::TextWrapped("The scene could not be loaded:\n%s", f.error.c_str());
            ImGui::PopStyleColor();
            ImGui::TextWrapped("Fix the file and press R, or pick another scene.");
        }
        ImGui::End();
    }
    drawShortcutWindow(actions_);
    return cell;
}

void Session::drawCell(const EngineFrame& f, const Rect& rect, int fb_w, int fb_h) {
    if (!f.has_scene || rect.w < 8 || rect.h < 8) return;
    // Keep the scale of the largest cell seen in this run, so drying is seen as shrinking (an auto-fit to
    // every frame would zoom in as the cell dries and hide exactly what the class should see).
    const auto track = [](UiState& ui, const EngineFrame& frame) {
        if (!frame.has_scene) return;
        if (ui.view_run_id != frame.run_id) {
            ui.view_run_id = frame.run_id;
            ui.view_half_extent_m = 0;
        }
        ui.view_half_extent_m = std::max(ui.view_half_extent_m,
                                         render::fitHalfExtent_m(frame.snapshot, render::wallCentroid(frame.snapshot)));
    };
    track(ui_, f);
    if (!comparing()) {
        drawOneCell(f, ui_, rect, ui_.view_half_extent_m, "", true, fb_w, fb_h);
        return;
    }
    // Side by side at one scale: the larger of the two cells sets it.
    const EngineFrame& fb = engine_b_->frame();
    track(ui_b_, fb);
    const double half = std::max(ui_.view_half_extent_m, fb.has_scene ? ui_b_.view_half_extent_m : 0.0);
    const float gap = 4.0f;
    const float w = 0.5f * (rect.w - gap);
    drawOneCell(f, ui_, Rect{rect.x, rect.y, w, rect.h}, half, "(a)", true, fb_w, fb_h);
    if (fb.has_scene) drawOneCell(fb, ui_, Rect{rect.x + w + gap, rect.y, w, rect.h}, half, "(b)", false, fb_w, fb_h);
}

// The field, colour lock and text size are the window's (ui_), shared by both cells in compare mode.
void Session::drawOneCell(const EngineFrame& f, UiState& ui, const Rect& rect, double half_extent_m, const char* label, bool press,
                          int fb_w, int fb_h) {
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplaySize.x > 0 ? fb_w / io.DisplaySize.x : 1.0f;
    const float sy = io.DisplaySize.y > 0 ? fb_h / io.DisplaySize.y : 1.0f;
    const int x = static_cast<int>(rect.x * sx), w = static_cast<int>(rect.w * sx);
    const int h = static_cast<int>(rect.h * sy);
    const int y_from_bottom = fb_h - static_cast<int>(rect.y * sy) - h;
    if (w < 8 || h < 8) return;

    render::RenderOptions options;
    options.width_px = w;
    options.height_px = h;
    options.field = ui.field;
    if (ui.colour_locked && ui.locked_field == ui.field) options.range = {false, ui.locked_min_si, ui.locked_max_si};
    options.half_extent_m = half_extent_m;
    options.panel_label = label;
    // Large-font mode enlarges the picture's text (header, colour bar, scale bar) as much as the panels'.
    options.text_scale = fontPixels(ui.large_font) / fontPixels(false);
    const float mx = (io.MousePos.x - rect.x) * sx, my = (io.MousePos.y - rect.y) * sy;
    const bool inside = !io.WantCaptureMouse && mx >= 0 && my >= 0 && mx < w && my < h;
    const render::ViewTransform view = render::computeViewTransform(f.snapshot, options);
    if (press)  // the mouse probe presses where the pointer is, in the picture's own pixels
        press_.handleMouse(f, actions_, view, mx, my, inside, ImGui::IsMouseDown(ImGuiMouseButton_Left));
    if (press) {  // where the picture and each cell of a tissue are in the window, for the input tests' pointer
        ui.item_rects["picture"] = {rect.x, rect.y, rect.x + rect.w, rect.y + rect.h};
        const render::WorldPoint pointer = view.toWorld(mx, my);
        ui.pointer_over_picture = inside;
        ui.pointer_x_m = pointer.x_m;
        ui.pointer_y_m = pointer.y_m;
        ui.cell_centres.clear();
        for (const Snapshot::CellReadout& c : f.snapshot.cells) {
            const render::PixelPoint p = view.toPixel(c.centre_x_m, c.centre_y_m);
            const float x0 = rect.x + static_cast<float>(p.x_px) / sx, y0 = rect.y + static_cast<float>(p.y_px) / sy;
            ui.cell_centres.push_back({x0, y0, x0, y0});
        }
        ui.hovered_cell = -1;
    }
    if (press && inside && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {  // its tooltip in the next frame's UI
        const render::WorldPoint p = view.toWorld(mx, my);
        ui.hovered_cell = hoveredCell(f.snapshot, p.x_m, p.y_m);
    }
    view_.bindForDrawing(w, h);
    renderer_.draw(f.snapshot, options);
    view_.blitToWindow(x, y_from_bottom);
}

void Session::openCompare(const std::string& scene_path) {
    engine_b_ = std::make_unique<EngineThread>(scene_path, ui_.speed, true, options_.accuracy_preset);
    actions_b_ = std::make_unique<GuiActions>(*engine_b_, scenes_, ui_b_);
    actions_.setPartner(engine_b_.get());
    actions_b_->setPartner(&engine_);
    selected_cell_ = 0;
}

void Session::closeCompare() {
    actions_.setPartner(nullptr);
    engine_.setTimeLimit(std::numeric_limits<double>::infinity());
    actions_b_.reset();
    engine_b_.reset();
    selected_cell_ = 0;
}

// Both engines may run at most a little ahead of the slower one (two measurement intervals of the faster
// one's step), so the two pictures always show the same simulated time to within that.
void Session::syncTimes() {
    if (!comparing()) return;
    const EngineFrame& a = engine_.frame();
    const EngineFrame& b = engine_b_->frame();
    if (!a.has_scene || !b.has_scene) {
        engine_.setTimeLimit(std::numeric_limits<double>::infinity());
        engine_b_->setTimeLimit(std::numeric_limits<double>::infinity());
        return;
    }
    const double lead = 2.0 * 100.0 * std::max(a.budget.dt_s, b.budget.dt_s);
    const double limit = std::min(a.snapshot.time_s, b.snapshot.time_s) + lead;
    engine_.setTimeLimit(limit);
    engine_b_->setTimeLimit(limit);
}

void Session::toggleRecording(const EngineFrame& f) {
    if (recording_) {
        recording_ = false;
        try {
            video_->finish();  // encodes what is queued, writes the index, renames the file into place
            ui_.tell("Recorded " + std::to_string(recorded_frames_) + " frames (" +
                     std::to_string(recorded_frames_ / std::max(1, options_.record_fps)) + " s at " +
                     std::to_string(options_.record_fps) + " frames/s) to " + record_path_.string());
        } catch (const std::exception& e) {
            ui_.tell(std::string("Could not save the video: ") + e.what(), 15.0);
        }
        video_.reset();
        return;
    }
    record_path_ = fs::absolute("cellsim_" + (f.scene_name.empty() ? "scene" : f.scene_name) + "_" + timestamp() + ".mp4");
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    try {
        render::VideoSettings settings;
        settings.width_px = fb_w;
        settings.height_px = fb_h;
        settings.frames_per_second = options_.record_fps;
        video_ = std::make_unique<render::VideoWriterQueue>(record_path_, settings);
        record_size_[0] = fb_w;
        record_size_[1] = fb_h;
    } catch (const std::exception& e) {
        ui_.tell(std::string("Cannot record: ") + e.what(), 15.0);
        return;
    }
    recording_ = true;
    recorded_frames_ = 0;
    ui_.tell("Recording a video to " + record_path_.string() + " (F9 stops)");
}

// Screenshot (F12) and recording: read the finished frame (UI included) before it is swapped away.
void Session::saveOutputs(const EngineFrame& f, int fb_w, int fb_h) {
    if (ui_.screenshot_requested) {
        ui_.screenshot_requested = false;
        const fs::path path =
            fs::absolute("cellsim_" + (f.scene_name.empty() ? "scene" : f.scene_name) + "_" + timestamp() + ".png");
        png_queue_.enqueue(path, fb_w, fb_h, capture_.readTopDown(fb_w, fb_h));  // encoded off this thread
        ui_.tell("Screenshot saved to " + path.string());
        check_png_errors_ = true;
    }
    if (recording_) {
        if (fb_w != record_size_[0] || fb_h != record_size_[1]) {  // a video keeps one size: a resize stops it
            toggleRecording(f);
            ui_.tell("Recording stopped: the window changed size. " + ui_.notice, 15.0);
        } else {
            // Encoded on the video's own thread; blocks only while 8 frames wait for it.
            video_->add(capture_.readTopDown(fb_w, fb_h));
            ++recorded_frames_;
        }
    }
    if (check_png_errors_ && png_queue_.pending() == 0) {
        check_png_errors_ = false;
        try {
            png_queue_.flush();  // nothing pending: returns at once, rethrowing a failed write
        } catch (const std::exception& e) {
            ui_.tell(std::string("Could not save: ") + e.what(), 15.0);
        }
    }
}

void Session::updateRates(const EngineFrame& f) {
    const auto now = Clock::now();
    ++fps_frames_;
    const double window_s = std::chrono::duration<double>(now - fps_since_).count();
    if (window_s >= 0.5) {
        fps_ = fps_frames_ / window_s;
        fps_frames_ = 0;
        fps_since_ = now;
    }
    if (!f.has_scene) return;
    if (f.run_id != rate_run_id_) {
        rate_run_id_ = f.run_id;
        rate_start_step_ = f.snapshot.step;
        rate_start_ = now;
    }
    rate_last_step_ = f.snapshot.step;
    rate_last_ = now;
}

void Session::drawFrame(const EngineFrame& f) {
    if (style_large_ != ui_.large_font) {  // between frames, as ImGui requires for fonts and style
        applyStyle(fonts_, ui_.large_font);
        style_large_ = ui_.large_font;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui_.item_rects.clear();
    handleShortcuts(f, actions_, key_presses_);
    key_presses_.clear();
    if (actions_.takeRecordToggle()) toggleRecording(f);
    if (ui_.compare_toggle_requested) {
        ui_.compare_toggle_requested = false;
        if (comparing()) closeCompare();
        else openCompare(f.scene_path.empty() ? options_.scene_path : f.scene_path);
    }
    const Rect cell = drawUi(f);
    drawCellTooltip(f.snapshot, ui_.hovered_cell);  // the cell the pointer was over when the picture was drawn
    ImGui::Render();

    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    view_.clearWindow(fb_w, fb_h, kPanelRgb[0], kPanelRgb[1], kPanelRgb[2]);
    drawCell(f, cell, fb_w, fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    saveOutputs(f, fb_w, fb_h);
}

int Session::run() {
    const auto start = Clock::now();
    int frames = 0, counted = 0;
    int status = 0;
    while (!glfwWindowShouldClose(window_) && !ui_.quit) {
        const auto frame_start = Clock::now();
        // Paused and nothing new from the engine: sleep until the user does something (or 0.25 s passes),
        // so a paused window costs no CPU. Running, poll and draw every frame.
        const bool idle = options_.frames == 0 && !engine_.frame().running && !ImGui::IsAnyItemActive() &&
                          engine_.frame().serial == drawn_serial_ && !recording_ &&
                          (!comparing() || (!engine_b_->frame().running && engine_b_->frame().serial == drawn_serial_b_));
        if (idle) glfwWaitEventsTimeout(0.25);
        else glfwPollEvents();
        engine_.refresh();
        if (comparing()) engine_b_->refresh();
        syncTimes();
        const EngineFrame& f = engine_.frame();
        if (f.has_scene && window_title_ != f.scene_name) {
            window_title_ = f.scene_name;
            glfwSetWindowTitle(window_, ("cellsim — " + f.scene_name).c_str());
        }

        // --frames counts from the first frame that shows the loaded scene (or its error), never hangs.
        const bool loaded = f.serial > 0 && (f.has_scene || !f.error.empty());
        const bool last = options_.frames > 0 &&
                          (loaded || std::chrono::duration<double>(frame_start - start).count() > kFirstFrameTimeout_s) &&
                          ++counted >= options_.frames;
        drawFrame(f);
        drawn_serial_ = f.serial;
        if (comparing()) drawn_serial_b_ = engine_b_->frame().serial;
        if (last && !options_.screenshot_path.empty()) {
            int fb_w = 0, fb_h = 0;
            glfwGetFramebufferSize(window_, &fb_w, &fb_h);
            try {
                render::writePngAtomic(options_.screenshot_path, fb_w, fb_h, capture_.readTopDown(fb_w, fb_h));
                std::printf("wrote %s\n", options_.screenshot_path.c_str());
            } catch (const std::exception& e) {
                std::fprintf(stderr, "cellsim gui: error: %s\n", e.what());
                status = 1;
            }
        }
        glfwSwapBuffers(window_);
        if (!options_.probe_path.empty()) {
            ProbeWindow pw;
            glfwGetWindowPos(window_, &pw.x, &pw.y);
            glfwGetWindowSize(window_, &pw.width, &pw.height);
            pw.recording = recording_;
            pw.frame = frames;
            if (comparing()) {
                pw.compare_frame = &engine_b_->frame();
                pw.selected_cell = selected_cell_;
            }
            writeProbe(options_.probe_path, f, ui_, pw);
        }
        engine_.frameShown();
        if (comparing()) engine_b_->frameShown();
        updateRates(f);
        ++frames;
        if (last) {
            if (!f.has_scene && status == 0) {
                std::fprintf(stderr, "cellsim gui: error: %s\n", f.error.empty() ? "scene did not load" : f.error.c_str());
                status = 2;
            }
            break;
        }
        if (options_.max_fps > 0)  // vsync may be off (Xvfb, some drivers): do not spin the CPU the engine needs
            std::this_thread::sleep_until(frame_start + std::chrono::duration_cast<Clock::duration>(
                                                            std::chrono::duration<double>(1.0 / options_.max_fps)));
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    const double engine_s = std::chrono::duration<double>(rate_last_ - rate_start_).count();
    std::fprintf(stderr, "cellsim gui: %d frames in %.2f s (%.1f fps); engine %.0f steps/s over its last run\n",
                 frames, wall_s, frames / std::max(wall_s, 1e-9),
                 engine_s > 0 ? static_cast<double>(rate_last_step_ - rate_start_step_) / engine_s : 0.0);
    if (recording_) toggleRecording(engine_.frame());
    try {
        png_queue_.flush();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cellsim gui: could not save: %s\n", e.what());
    }
    return status;
}

void printGlfwError(int code, const char* text) { std::fprintf(stderr, "cellsim gui: GLFW error %d: %s\n", code, text); }

}  // namespace

void printNoDisplay() {
    std::fprintf(stderr,
                 "cellsim gui: no display (DISPLAY / WAYLAND_DISPLAY unset or not reachable); without one use the "
                 "headless commands `cellsim run`, `cellsim render`, `cellsim figure3`\n");
}

int runGui(const GuiOptions& options) {
    if (!displayAvailable()) {
        printNoDisplay();
        return 2;
    }
    glfwSetErrorCallback(printGlfwError);
    if (!glfwInit()) {
        printNoDisplay();
        return 2;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // the cell is multisampled in its own target (ViewTarget)
    GLFWwindow* window = glfwCreateWindow(options.width_px, options.height_px, "cellsim", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "cellsim gui: cannot open an OpenGL 3.3 window here; the headless commands "
                             "`cellsim run`, `cellsim render`, `cellsim figure3` need none\n");
        glfwTerminate();
        return 2;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int status = 0;
    try {
        Session session(window, options);
        status = session.run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cellsim gui: error: %s\n", e.what());
        status = 1;
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return status;
}

}  // namespace cellsim::app::gui
