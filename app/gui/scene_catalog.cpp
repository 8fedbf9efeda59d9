#include "app/gui/scene_catalog.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>

#include "engine/scene/scene.hpp"

namespace cellsim::app::gui {
namespace {

std::string canonical(const std::string& path) {
    std::error_code ec;
    const auto p = std::filesystem::weakly_canonical(path, ec);
    return ec ? path : p.string();
}

}  // namespace

SceneCatalog::SceneCatalog(const std::vector<std::string>& files) {
    for (const std::string& file : files) {
        SceneEntry e;
        e.path = file;
        try {
            const Scene scene = loadScene(file);
            e.name = scene.name;
            e.category = scene.category.empty() ? "other" : scene.category;
            e.description = scene.description;
        } catch (const std::exception& error) {
            e.name = std::filesystem::path(file).stem().string();
            e.category = "unloadable";
            e.description = error.what();
        }
        entries_.push_back(std::move(e));
    }
    std::stable_sort(entries_.begin(), entries_.end(), [](const SceneEntry& a, const SceneEntry& b) {
        return a.category != b.category ? a.category < b.category : a.name < b.name;
    });
}

int SceneCatalog::indexOf(const std::string& path) const {
    const std::string wanted = canonical(path);
    for (std::size_t i = 0; i < entries_.size(); ++i)
        if (canonical(entries_[i].path) == wanted) return static_cast<int>(i);
    return -1;
}

std::string SceneCatalog::neighbour(const std::string& path, int direction) const {
    if (entries_.empty()) return path;
    const int n = static_cast<int>(entries_.size());
    const int i = indexOf(path);
    const int next = i < 0 ? 0 : ((i + direction) % n + n) % n;
    return entries_[static_cast<std::size_t>(next)].path;
}

}  // namespace cellsim::app::gui
