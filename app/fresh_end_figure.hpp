#pragma once
// The paper's figure 3 from one run of a scene: the state at the protocol's fresh reference (MODEL §4.1) and
// the run's end state side by side, at one scale and one colour range. Shared by `cellsim figure3 --scene` and
// the headless main job.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/run/runner.hpp"
#include "engine/snapshot.hpp"
#include "render/render_options.hpp"

namespace cellsim::app {

// The snapshot taken the first time the runner's fresh reference is known (call after every advance).
struct FreshCapture {
    Snapshot snapshot;
    bool have = false;
    void observe(const Runner& runner);
};

// Writes out/figure3.png (fresh | end, labelled "(a) fresh", "(b) dried"); with `panels` also fresh.png and
// dried.png, each alone at the shared scale. Returns the paths written, in that order.
std::vector<std::filesystem::path> writeFreshEndFigure(const std::filesystem::path& out, const Snapshot& fresh,
                                                       const Snapshot& end, const render::RenderOptions& options,
                                                       bool panels);

}  // namespace cellsim::app
