#pragma once
// Everything the user can do, in one place: the buttons, the menu and the keyboard shortcuts all call these,
// so a shortcut and its button can never do different things.
#include <string>

#include "app/engine_thread/engine_frame.hpp"
#include "app/engine_thread/engine_thread.hpp"
#include "app/gui/scene_catalog.hpp"
#include "app/gui/ui_state.hpp"

namespace cellsim::app::gui {

// One classroom water preset: an external water potential for the scene's osmotic_transport, chosen relative
// to the scene's own osmotic potential Pi so that each gives a steady state on every scene (MODEL §4.2).
struct WaterPreset {
    enum class Kind {
        Fresh,       // Psi_e = 0: turgor rises to -Pi
        TurgorLoss,  // Psi_e = Pi: turgor falls to 0, the cell keeps its water
        Dried,       // fixed solute, Psi_e = Pi / X: the water falls to the fraction X (needs the dried recipe)
    };
    const char* id;           // "turgor_loss"
    const char* label;        // "Turgor loss"
    const char* explanation;  // tooltip
    Kind kind;
};
// The water fraction the Dried preset dries to, X/X0 = Pi_ref / Psi_e (MODEL §4.2 P2; §4.4.1 shows it sound).
constexpr double kDriedWaterFraction = 0.4;
// The Psi_e a preset sets, for osmotic (reference) potential pi_Pa.
double presetExternalPotential_Pa(const WaterPreset& p, double pi_Pa);
const WaterPreset* waterPresets(int& count);

class GuiActions {
public:
    GuiActions(EngineThread& engine, const SceneCatalog& scenes, UiState& ui) : engine_(engine), scenes_(scenes), ui_(ui) {}

    // Play/pause, single step and reset act on the partner too (compare mode: one play/pause for both cells).
    void togglePlay(const EngineFrame& f) { both(cmd::SetRunning{!f.running}); }
    void step(std::uint64_t steps = 1) { both(cmd::Step{steps}); }
    void reset() { both(cmd::Reset{}); }
    void setPartner(EngineThread* partner) { partner_ = partner; }
    void toggleCompare() { ui_.compare_toggle_requested = true; }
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
        both(cmd::SetSpeed{speed});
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
    void setField(render::Field field) {
        if (field != ui_.field) ui_.colour_locked = false;
        ui_.field = field;
    }
    // Holds the colour bar at the range it shows now for the current field (locked) or lets it follow again.
    void lockColourRange(const EngineFrame& f, bool locked);
    void quit() { ui_.quit = true; }

    const SceneCatalog& scenes() const { return scenes_; }
    UiState& ui() { return ui_; }

private:
    void both(const Command& c) {
        engine_.push(c);
        if (partner_) partner_->push(c);
    }
    EngineThread& engine_;
    EngineThread* partner_ = nullptr;
    const SceneCatalog& scenes_;
    UiState& ui_;
    bool record_toggle_requested_ = false;
};

bool sceneHasEffect(const EngineFrame& f, const std::string& effect);

}  // namespace cellsim::app::gui
