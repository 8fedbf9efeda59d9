#pragma once
// The scenes the picker offers, grouped by category (assets/scenes/**.toml, read once at start).
#include <string>
#include <vector>

namespace cellsim::app::gui {

struct SceneEntry {
    std::string path, name, category, description;
};

class SceneCatalog {
public:
    // Reads the name, category and description of each file; a file that fails to load is listed under
    // "unloadable" with its error as description, so it can still be picked and its error read.
    explicit SceneCatalog(const std::vector<std::string>& files);

    const std::vector<SceneEntry>& entries() const { return entries_; }  // by category, then name
    int indexOf(const std::string& path) const;  // -1 when the path is not in the catalog
    // The neighbour of `path` in picker order (wrapping round); `path` itself when the catalog is empty.
    std::string neighbour(const std::string& path, int direction) const;

private:
    std::vector<SceneEntry> entries_;
};

}  // namespace cellsim::app::gui
