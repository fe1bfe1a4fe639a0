// shader_watch.h — notices when the GLSL files of a folder change on disk (no ImGui, no GL), for the
// explorer's "watch shaders/" toggle: the explorer polls it a few times a second and calls
// Renderer::reloadShadersFromDisk() when something changed.
//
// Polling (modification time and size of each file) rather than inotify keeps it portable and
// simple; a few stat() calls per poll cost nothing next to a frame. Only the folder's own regular
// files with a shader extension (.glsl, .vert, .frag, .geom, .tesc, .tese, .comp) are watched, not
// subfolders, since those are the files the renderer reads (shader_dir in renderer.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace shadelab::app {

bool isShaderFileName(const std::filesystem::path& name);

class ShaderFolderWatch {
public:
    // Records the folder's current state as the baseline (a missing folder is not an error here:
    // problem() says so, and the files count as added once it appears).
    explicit ShaderFolderWatch(std::filesystem::path folder);

    // Scans again. Returns the names of the files added, removed or modified (time or size) since the
    // previous scan, sorted; empty when nothing changed.
    std::vector<std::string> poll();

    const std::filesystem::path& folder() const { return folder_; }
    std::size_t fileCount() const { return stamps_.size(); }
    // Why the last scan saw no folder ("… does not exist" / "… is not a folder"), or empty.
    const std::string& problem() const { return problem_; }

private:
    struct Stamp {
        std::filesystem::file_time_type modified{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    std::map<std::string, Stamp> scan();

    std::filesystem::path folder_;
    std::map<std::string, Stamp> stamps_;
    std::string problem_;
};

}  // namespace shadelab::app
