// document.h — the explorer's notion of "the open preset": its path, whether it has unsaved changes,
// the recent-files list and where the explorer keeps its settings. No ImGui, no GL.
//
// Modified tracking compares the Scene being edited against the Scene last loaded or saved (value
// equality, Scene::operator==), so undoing an edit by hand clears the "modified" marker again.
#pragma once

#include "shadelab/scene.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shadelab::app {

class Document {
public:
    // An untitled document whose "saved" state is `scene` (the built-in default scene at start-up).
    explicit Document(Scene scene = defaultScene());

    // After opening a preset (or starting a new untitled scene: pass an empty path).
    void reset(const Scene& scene, const std::filesystem::path& path);
    // After a successful save of `scene` to `path`.
    void markSaved(const Scene& scene, const std::filesystem::path& path);

    bool isModified(const Scene& current) const { return !(current == saved_); }
    bool hasPath() const { return !path_.empty(); }
    const std::filesystem::path& path() const { return path_; }
    const Scene& savedScene() const { return saved_; }
    // The folder relative OBJ paths are resolved against: the preset's folder, or the current working
    // directory for an untitled document.
    std::filesystem::path baseDirectory() const;
    // e.g. "Gold sphere (gold_sphere.json) — modified — shadelab".
    std::string windowTitle(const Scene& current) const;

private:
    Scene saved_;
    std::filesystem::path path_;  // absolute; empty while untitled
};

// The absolute OBJ path a MeshDesc refers to, relative paths taken from `base_dir`. Empty when the
// mesh is not an OBJ file.
std::filesystem::path resolveObjPath(const MeshDesc& mesh, const std::filesystem::path& base_dir);
// Re-expresses a relative OBJ path that was relative to `old_base` so it is relative to `new_base`
// (used by "Save as" into another folder). Absolute paths and non-OBJ meshes are returned unchanged.
MeshDesc rebaseObjPath(MeshDesc mesh, const std::filesystem::path& old_base, const std::filesystem::path& new_base);

// Most-recently-used preset paths, newest first, without duplicates, at most `capacity` entries.
class RecentFiles {
public:
    explicit RecentFiles(std::size_t capacity = 10);

    // Moves `path` (made absolute) to the front; drops the oldest entry beyond the capacity.
    void add(const std::filesystem::path& path);
    void remove(const std::filesystem::path& path);
    void clear() { items_.clear(); }
    const std::vector<std::filesystem::path>& items() const { return items_; }
    std::size_t capacity() const { return capacity_; }

    // {"shadelab_recent": 1, "files": ["/abs/a.json", ...]}
    std::string toJson() const;
    // Replaces the list from JSON text. Throws std::runtime_error naming the problem for text that is
    // not such an object; entries beyond the capacity are dropped.
    void fromJson(const std::string& text);

    // Reads `file`. A missing file leaves an empty list and returns ""; an unreadable or malformed one
    // leaves an empty list and returns a message saying what was wrong (never throws).
    std::string load(const std::filesystem::path& file);
    // Writes `file` atomically (temporary file + rename), creating its folder. Throws
    // std::runtime_error naming the file on failure.
    void save(const std::filesystem::path& file) const;

private:
    std::size_t capacity_;
    std::vector<std::filesystem::path> items_;
};

// Where the explorer keeps recent.json and imgui.ini: $XDG_CONFIG_HOME/shadelab when that variable is
// an absolute path, else $HOME/.config/shadelab, else empty (nothing is persisted). `getenv` is
// injectable for the tests.
using EnvLookup = std::function<const char*(const char*)>;
std::filesystem::path configDirectory(const EnvLookup& getenv);
std::filesystem::path configDirectory();  // uses std::getenv

}  // namespace shadelab::app
