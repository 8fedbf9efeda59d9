#include "app/scene_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace cellsim::app {

namespace fs = std::filesystem;

std::string sceneDirectory() {
    if (const char* env = std::getenv("CELLSIM_ASSETS")) return std::string(env) + "/scenes";
    return std::string(CELLSIM_ASSET_DIR) + "/scenes";
}

std::string resolveScene(const std::string& arg) {
    if (fs::exists(arg)) return arg;
    const fs::path named = fs::path(sceneDirectory()) / (arg + ".toml");
    if (arg.find(".toml") == std::string::npos && fs::exists(named)) return named.string();
    return arg;  // the loader reports "cannot open"
}

std::vector<std::string> listSceneFiles() {
    std::vector<std::string> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(sceneDirectory(), ec); !ec && it != fs::end(it); it.increment(ec))
        if (it->is_regular_file() && it->path().extension() == ".toml") files.push_back(it->path().string());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace cellsim::app
