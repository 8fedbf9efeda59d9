#include "app/scene_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace cellsim::app {

namespace fs = std::filesystem;

std::string assetDirectory() {
    if (const char* env = std::getenv("CELLSIM_ASSETS")) return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "cellsim";
        if (fs::is_directory(installed / "scenes", ec)) return installed.string();
    }
    return CELLSIM_ASSET_DIR;
}

std::string sceneDirectory() { return assetDirectory() + "/scenes"; }

std::string referenceDirectory() { return assetDirectory() + "/reference"; }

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
