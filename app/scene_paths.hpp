#pragma once
#include <string>
#include <vector>

namespace cellsim::app {

// The asset directory (scenes/, reference/): $CELLSIM_ASSETS if set; else <prefix>/share/cellsim beside an
// installed binary (<prefix>/bin/cellsim, `cmake --install`); else the source tree's assets/.
std::string assetDirectory();
std::string sceneDirectory();      // assetDirectory()/scenes
std::string referenceDirectory();  // assetDirectory()/reference: the built-in measured data sets
// A scene argument is a file path, or a scene name such as "fresh_cell" or "hard/high_turgor".
std::string resolveScene(const std::string& arg);
std::vector<std::string> listSceneFiles();  // every .toml below sceneDirectory(), sorted

}  // namespace cellsim::app
