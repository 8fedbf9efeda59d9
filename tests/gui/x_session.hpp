#pragma once
// Real input for window tests: an Xvfb server of our own, `cellsim gui --probe FILE` on it, and xdotool (XTest:
// the same pointer and key events a user's hardware makes). The probe file tells where the controls are and
// what the engine holds (app/gui/ui_probe.hpp).
#include <sys/types.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cellsim::test {

bool haveCommand(const std::string& name);

struct Rect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// One probe file, parsed.
struct Probe {
    std::map<std::string, std::string> fields;   // "running" -> "1"
    std::map<std::string, double> params;        // "osmotic_transport.permeability_m_Pa_s" -> 5e-06
    std::map<std::string, Rect> rects;           // "preset.dried" -> window pixels
    std::map<std::string, double> editing;       // a slider being dragged: the value it shows
    bool valid = false;
    double number(const std::string& key) const;
    double param(const std::string& id) const;  // NaN when the engine does not report it
    std::string text(const std::string& key) const;
};

class XServer {
public:
    XServer(int width, int height);  // starts Xvfb on a free display; check ok()
    ~XServer();
    bool ok() const { return pid_ > 0 && !display_.empty(); }
    const std::string& display() const { return display_; }

private:
    pid_t pid_ = -1;
    std::string display_;
};

class GuiApp {
public:
    // Starts `cellsim gui <args> --probe <dir>/probe.txt` in `dir` on the server's display.
    GuiApp(const XServer& x, const std::string& dir, const std::vector<std::string>& args);
    ~GuiApp();
    Probe probe() const;
    // Polls the probe (every 50 ms) until pred holds; false after timeout_s.
    bool waitFor(const std::function<bool(const Probe&)>& pred, double timeout_s, Probe* last = nullptr) const;
    // Waits for at least `frames` more frames to be drawn (input has then been seen by the window).
    bool waitFrames(int frames, double timeout_s = 30) const;
    bool running() const;
    int wait(double timeout_s);  // exit status, -1 on timeout (then killed)
    const std::string& log() const { return log_; }
    std::string logText() const;

    // xdotool on this display; coordinates are window pixels (the window's screen position is added).
    void xdo(const std::string& args) const;
    void moveTo(double x, double y) const;
    void press(const std::string& key) const;  // "space", "bracketright", "ctrl+q"
    void click(const Rect& r) const;           // the centre of a control
    // Presses the button at (x0, y), moves to x1 in `steps` motions, and releases; returns the probe taken
    // while the button was still held (what the widget showed during the drag).
    Probe drag(double x0, double x1, double y, int steps = 8) const;

private:
    std::string display_, dir_, probe_path_, log_;
    mutable pid_t pid_ = -1;
    mutable int exit_status_ = -1;
    mutable int win_x_ = 0, win_y_ = 0;
};

}  // namespace cellsim::test
