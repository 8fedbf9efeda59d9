#pragma once
// Everything the user can do, in one place: the buttons, the menu and the keyboard shortcuts all call these,
// so a shortcut and its button can never do different things.
#include <string>

#include "app/engine_thread/engine_frame.hpp"
#include "app/engine_thread/engine_thread.hpp"
#include "app/gui/scene_catalog.hpp"
#include "app/gui/ui_state.hpp"

namespace cellsim::app::gui {

// One classroom water preset: an external water potential for the scene's osmotic_transport.
struct WaterPreset {
    const char* label;        // "Turgor loss"
    const char* explanation;  // tooltip
    double external_potential_Pa;
};
const WaterPreset* waterPresets(int& count);

class GuiActions {
public:
    GuiActions(EngineThread& engine, const SceneCatalog& scenes, UiState& ui) : engine_(engine), scenes_(scenes), ui_(ui) {}

    void togglePlay(const EngineFrame& f) { engine_.push(cmd::SetRunning{!f.running}); }
    void step(std::uint64_t steps = 1) { engine_.push(cmd::Step{steps}); }
    void reset() { engine_.push(cmd::Reset{}); }
    void loadScene(const std::string& path) { engine_.push(cmd::LoadScene{path}); }
    void neighbourScene(const EngineFrame& f, int direction) { loadScene(scenes_.neighbour(f.scene_path, direction)); }
    void setParameter(const std::string& table, const std::string& key, double value_si) {
        engine_.push(cmd::SetParameter{table, key, value_si});
    }
    void releaseHeld() { engine_.push(cmd::ReleaseHeld{}); }
    // An accuracy preset (engine/scene/presets.hpp) or "" for each scene's own settings: restarts the scene.
    void setAccuracyPreset(const std::string& name) {
        engine_.push(cmd::SetAccuracyPreset{name});
        ui_.tell(name.empty() ? "Accuracy: the scene's own settings (restarted)" : "Accuracy preset: " + name + " (restarted)");
    }
    void setSpeed(const Speed& speed) {
        ui_.speed = speed;
        engine_.push(cmd::SetSpeed{speed});
    }
    // Applies the preset to osmotic_transport, or says why it cannot.
    void applyWaterPreset(const EngineFrame& f, const WaterPreset& p);

    void screenshot() { ui_.screenshot_requested = true; }
    void toggleRecording() { record_toggle_requested_ = true; }
    bool takeRecordToggle() {
        const bool t = record_toggle_requested_;
        record_toggle_requested_ = false;
        return t;
    }
    void toggleHideUi() { ui_.hide_ui = !ui_.hide_ui; }
    void toggleLargeFont() { ui_.large_font = !ui_.large_font; }
    void setField(render::Field field) { ui_.field = field; }
    void quit() { ui_.quit = true; }

    const SceneCatalog& scenes() const { return scenes_; }
    UiState& ui() { return ui_; }

private:
    EngineThread& engine_;
    const SceneCatalog& scenes_;
    UiState& ui_;
    bool record_toggle_requested_ = false;
};

bool sceneHasEffect(const EngineFrame& f, const std::string& effect);

}  // namespace cellsim::app::gui
