#pragma once
#include <string>
#include <vector>

namespace cellsim::app {

// The scene directory: $CELLSIM_ASSETS/scenes if set, else the source tree's assets/scenes.
std::string sceneDirectory();
// A scene argument is a file path, or a scene name such as "fresh_cell" or "hard/high_turgor".
std::string resolveScene(const std::string& arg);
std::vector<std::string> listSceneFiles();  // every .toml below sceneDirectory(), sorted

}  // namespace cellsim::app
