#include "example_files.h"

#include "common/data_dir.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

std::vector<fs::path> exampleFolders() {
    std::error_code ec;
    const fs::path folder = fs::canonical(examplesDir(), ec);
    if (ec || !fs::is_directory(folder, ec)) return {};
    return {folder};
}

namespace {
bool hasExtension(const fs::path& p, const char* ext) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e == ext;
}
bool byFileName(const fs::path& a, const fs::path& b) {
    return a.filename() != b.filename() ? a.filename() < b.filename() : a < b;
}
}  // namespace

ExampleFiles findExampleFiles(const std::vector<fs::path>& folders) {
    ExampleFiles files;
    for (const fs::path& folder : folders) {
        std::error_code ec;
        for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
            if (it->is_regular_file(ec) && hasExtension(it->path(), ".json")) files.presets.push_back(it->path());
        }
        ec.clear();
        for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
             !ec && it != end; it.increment(ec)) {
            if (it.depth() > 3) {
                it.disable_recursion_pending();
                continue;
            }
            if (it->is_regular_file(ec) && hasExtension(it->path(), ".obj")) files.objs.push_back(it->path());
        }
    }
    std::sort(files.presets.begin(), files.presets.end(), byFileName);
    std::sort(files.objs.begin(), files.objs.end(), byFileName);
    return files;
}

namespace {
// Presets are small; anything larger is not worth opening just to decide whether to list it.
constexpr std::uintmax_t kMaxListedPresetBytes = 1u << 20;

bool isPresetFile(const fs::path& path) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxListedPresetBytes) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    return doc.is_object() && doc.contains("shadelab");
}
}  // namespace

std::vector<ListedPreset> listPresets(const std::vector<fs::path>& folders) {
    std::vector<ListedPreset> listed;
    for (const fs::path& folder : folders) {
        std::error_code ec;
        for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
             !ec && it != end; it.increment(ec)) {
            if (it.depth() > 3) {
                it.disable_recursion_pending();
                continue;
            }
            if (!it->is_regular_file(ec) || !hasExtension(it->path(), ".json") || !isPresetFile(it->path())) continue;
            listed.push_back({it->path(), it->path().lexically_relative(folder).generic_string()});
        }
    }
    std::sort(listed.begin(), listed.end(), [](const ListedPreset& a, const ListedPreset& b) {
        return a.label != b.label ? a.label < b.label : a.path < b.path;
    });
    return listed;
}

}  // namespace shadelab::app
