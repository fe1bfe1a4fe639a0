#include "shader_watch.h"

#include <algorithm>
#include <array>
#include <string_view>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

bool isShaderFileName(const fs::path& name) {
    static constexpr std::array<std::string_view, 7> kExtensions{".glsl", ".vert", ".frag", ".geom",
                                                                 ".tesc", ".tese", ".comp"};
    const std::string ext = name.extension().string();
    return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

ShaderFolderWatch::ShaderFolderWatch(fs::path folder) : folder_(std::move(folder)) { stamps_ = scan(); }

std::map<std::string, ShaderFolderWatch::Stamp> ShaderFolderWatch::scan() {
    std::map<std::string, Stamp> stamps;
    std::error_code ec;
    if (!fs::exists(folder_, ec)) {
        problem_ = folder_.string() + " does not exist";
        return stamps;
    }
    if (!fs::is_directory(folder_, ec)) {
        problem_ = folder_.string() + " is not a folder";
        return stamps;
    }
    problem_.clear();
    // An editor may replace a file while we look (write to a temporary file, rename): any entry that
    // vanishes mid-scan is simply missing from this scan and shows up as changed in the next one.
    for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::directory_entry& entry = *it;
        std::error_code entry_ec;
        if (!entry.is_regular_file(entry_ec) || !isShaderFileName(entry.path().filename())) continue;
        Stamp stamp;
        stamp.modified = fs::last_write_time(entry.path(), entry_ec);
        if (entry_ec) continue;
        stamp.size = fs::file_size(entry.path(), entry_ec);
        if (entry_ec) continue;
        stamps[entry.path().filename().string()] = stamp;
    }
    return stamps;
}

std::vector<std::string> ShaderFolderWatch::poll() {
    std::map<std::string, Stamp> now = scan();
    std::vector<std::string> changed;
    for (const auto& [name, stamp] : now) {
        const auto before = stamps_.find(name);
        if (before == stamps_.end() || !(before->second == stamp)) changed.push_back(name);
    }
    for (const auto& [name, stamp] : stamps_) {
        if (!now.contains(name)) changed.push_back(name);
    }
    std::sort(changed.begin(), changed.end());
    stamps_ = std::move(now);
    return changed;
}

}  // namespace shadelab::app
