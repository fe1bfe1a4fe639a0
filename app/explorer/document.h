// document.h — the explorer's notion of "the open preset": its path, whether it has unsaved changes,
// whether it may be saved over, the recent-files list and where the explorer keeps its settings and
// the user's presets. No ImGui, no GL.
//
// Modified tracking compares the Scene being edited against the Scene last loaded or saved (value
// equality, Scene::operator==), so undoing an edit by hand clears the "modified" marker again.
//
// Read-only documents: a preset under one of the example folders (exampleFolders(): the source
// tree's examples/, an installed share/shadelab/examples) is never written. Save on such a document
// acts as Save As and proposes the user's presets folder; Save As into an example folder is refused.
#pragma once

#include "display_settings.h"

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

    // After opening a preset (or starting a new untitled scene: pass an empty path). `read_only`:
    // the file must not be saved over (isReadOnlyPath).
    void reset(const Scene& scene, const std::filesystem::path& path, bool read_only = false);
    // After a successful save of `scene` to `path` (never a read-only path: the document becomes
    // writable).
    void markSaved(const Scene& scene, const std::filesystem::path& path);

    bool isModified(const Scene& current) const { return !(current == saved_); }
    bool hasPath() const { return !path_.empty(); }
    const std::filesystem::path& path() const { return path_; }
    bool isReadOnly() const { return read_only_; }
    const Scene& savedScene() const { return saved_; }
    // The folder relative OBJ paths are resolved against: the preset's folder, or the current working
    // directory for an untitled document.
    std::filesystem::path baseDirectory() const;
    // e.g. "Gold sphere (gold_sphere.json) — modified — shadelab", "... (gold.json) — read-only — ...".
    std::string windowTitle(const Scene& current) const;
    // e.g. "gold_sphere.json", "gold.json (read-only)", "untitled": the menu bar's label.
    std::string label() const;

private:
    Scene saved_;
    std::filesystem::path path_;  // absolute; empty while untitled
    bool read_only_ = false;
};

// True when `path` (made absolute, links resolved as far as they exist) lies inside one of `folders`
// (the folders themselves compared canonically). Never throws.
bool isReadOnlyPath(const std::filesystem::path& path, const std::vector<std::filesystem::path>& folders);
// Why Save As may not write `target`, or "" when it may: a target inside one of the read-only
// `folders` is refused with a message naming it and pointing at `presets_folder`.
std::string saveRefusal(const std::filesystem::path& target, const std::vector<std::filesystem::path>& folders,
                        const std::filesystem::path& presets_folder);
// The path Save As proposes: the document's own path when it is writable; for a read-only or
// untitled document, its file name ("untitled.json" without one) in `presets_folder` (or in
// `fallback_folder` when `presets_folder` is empty).
std::filesystem::path proposedSavePath(const Document& document, const std::filesystem::path& presets_folder,
                                       const std::filesystem::path& fallback_folder);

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

    // {"shadelab_recent": 1, "files": ["/abs/a.json", ...]}
    std::string toJson() const;
    // Replaces the list from JSON text. Throws std::runtime_error naming the problem for text that is
    // not such an object; entries beyond the capacity are dropped.
    void fromJson(const std::string& text);

    // Reads `file`. A missing file leaves an empty list and returns ""; an unreadable or malformed one
    // leaves an empty list and returns a message saying what was wrong (never throws).
    std::string load(const std::filesystem::path& file);
    // Writes `file` through the core's file writer (atomic: temporary file + rename), creating its
    // folder. Throws std::runtime_error (WriteError for the write itself) naming the file on failure.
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

// Where Save As proposes to keep the user's own presets: $XDG_DATA_HOME/shadelab/presets when that
// variable is an absolute path, else $HOME/.local/share/shadelab/presets, else empty. Not created
// here: the explorer creates it on the first save into it.
std::filesystem::path userPresetsDirectory(const EnvLookup& getenv);
std::filesystem::path userPresetsDirectory();  // uses std::getenv

}  // namespace shadelab::app
