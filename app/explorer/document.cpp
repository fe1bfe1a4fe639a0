#include "document.h"

#include "shadelab/file_writer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

namespace {
fs::path absoluteNormal(const fs::path& p) {
    if (p.empty()) return p;
    std::error_code ec;
    fs::path abs = fs::absolute(p, ec);
    if (ec) abs = p;
    return abs.lexically_normal();
}
}  // namespace

// ---- Document ------------------------------------------------------------------------------------

Document::Document(Scene scene) : saved_(std::move(scene)) {}

void Document::reset(const Scene& scene, const fs::path& path, bool read_only) {
    saved_ = scene;
    path_ = absoluteNormal(path);
    read_only_ = read_only && !path_.empty();
}

void Document::markSaved(const Scene& scene, const fs::path& path) { reset(scene, path, false); }

fs::path Document::baseDirectory() const {
    if (hasPath()) return path_.parent_path();
    std::error_code ec;
    fs::path cwd = fs::current_path(ec);
    return ec ? fs::path{} : cwd;
}

std::string Document::windowTitle(const Scene& current) const {
    std::string title = current.name.empty() ? std::string("untitled") : current.name;
    if (hasPath()) title += " (" + path_.filename().string() + ")";
    if (read_only_) title += " \u2014 read-only";
    if (isModified(current)) title += " \u2014 modified";
    title += " \u2014 shadelab";
    return title;
}

std::string Document::label() const {
    if (!hasPath()) return "untitled";
    return path_.filename().string() + (read_only_ ? " (read-only)" : "");
}

namespace {
// Canonical as far as the path exists (a file about to be created has no canonical form yet).
fs::path comparable(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(absoluteNormal(p), ec);
    return ec ? absoluteNormal(p) : c.lexically_normal();
}

bool inside(const fs::path& path, const fs::path& folder) {
    const fs::path rel = path.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}
}  // namespace

bool isReadOnlyPath(const fs::path& path, const std::vector<fs::path>& folders) {
    if (path.empty()) return false;
    const fs::path p = comparable(path);
    for (const fs::path& folder : folders) {
        if (!folder.empty() && inside(p, comparable(folder))) return true;
    }
    return false;
}

std::string saveRefusal(const fs::path& target, const std::vector<fs::path>& folders, const fs::path& presets_folder) {
    if (!isReadOnlyPath(target, folders)) return {};
    std::string message = absoluteNormal(target).string() + " is inside the examples folder, which is read-only.";
    if (!presets_folder.empty()) message += " Save your copy in " + presets_folder.string() + " instead.";
    return message;
}

fs::path proposedSavePath(const Document& document, const fs::path& presets_folder, const fs::path& fallback_folder) {
    if (document.hasPath() && !document.isReadOnly()) return document.path();
    const fs::path name = document.hasPath() ? document.path().filename() : fs::path("untitled.json");
    return (presets_folder.empty() ? fallback_folder : presets_folder) / name;
}

fs::path resolveObjPath(const MeshDesc& mesh, const fs::path& base_dir) {
    if (mesh.shape != MeshShape::Obj || mesh.obj_path.empty()) return {};
    const fs::path obj(mesh.obj_path);
    if (obj.is_absolute()) return obj.lexically_normal();
    return absoluteNormal(base_dir / obj);
}

MeshDesc rebaseObjPath(MeshDesc mesh, const fs::path& old_base, const fs::path& new_base) {
    if (mesh.shape != MeshShape::Obj || mesh.obj_path.empty()) return mesh;
    const fs::path obj(mesh.obj_path);
    // Saving back into the same folder writes the reference exactly as it was read ("./a.obj" stays).
    if (obj.is_absolute() || absoluteNormal(new_base).lexically_relative(absoluteNormal(old_base)) == ".") return mesh;
    const fs::path absolute = absoluteNormal(old_base / obj);
    const fs::path relative = absolute.lexically_relative(absoluteNormal(new_base));
    // lexically_relative is empty when no relative path exists (e.g. different roots); an absolute
    // path is always correct, so fall back to it.
    mesh.obj_path = relative.empty() ? absolute.string() : relative.generic_string();
    return mesh;
}

// ---- RecentFiles ---------------------------------------------------------------------------------

RecentFiles::RecentFiles(std::size_t capacity) : capacity_(capacity) {
    if (capacity_ == 0) throw std::invalid_argument("RecentFiles: capacity must be at least 1");
}

void RecentFiles::add(const fs::path& path) {
    const fs::path abs = absoluteNormal(path);
    if (abs.empty()) return;
    remove(abs);
    items_.insert(items_.begin(), abs);
    if (items_.size() > capacity_) items_.resize(capacity_);
}

void RecentFiles::remove(const fs::path& path) {
    const fs::path abs = absoluteNormal(path);
    std::erase(items_, abs);
}

std::string RecentFiles::toJson() const {
    nlohmann::json files = nlohmann::json::array();
    for (const fs::path& p : items_) files.push_back(p.string());
    return nlohmann::json{{"shadelab_recent", 1}, {"files", files}}.dump(2) + "\n";
}

void RecentFiles::fromJson(const std::string& text) {
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) throw std::runtime_error("not valid JSON");
    if (!doc.is_object()) throw std::runtime_error("expected a JSON object");
    const auto version = doc.find("shadelab_recent");
    if (version == doc.end() || !version->is_number_integer() || version->get<int>() != 1) {
        throw std::runtime_error("\"shadelab_recent\": expected 1");
    }
    const auto files = doc.find("files");
    if (files == doc.end() || !files->is_array()) throw std::runtime_error("\"files\": expected an array of paths");
    std::vector<fs::path> parsed;
    for (std::size_t i = 0; i < files->size(); ++i) {
        const nlohmann::json& entry = (*files)[i];
        if (!entry.is_string() || entry.get<std::string>().empty()) {
            throw std::runtime_error("\"files\"[" + std::to_string(i) + "]: expected a non-empty path string");
        }
        const fs::path p = absoluteNormal(entry.get<std::string>());
        if (std::find(parsed.begin(), parsed.end(), p) == parsed.end()) parsed.push_back(p);
    }
    if (parsed.size() > capacity_) parsed.resize(capacity_);
    items_ = std::move(parsed);
}

std::string RecentFiles::load(const fs::path& file) {
    items_.clear();
    std::error_code ec;
    if (!fs::exists(file, ec)) return {};
    std::ifstream in(file, std::ios::binary);
    if (!in) return file.string() + ": cannot be read";
    std::ostringstream text;
    text << in.rdbuf();
    try {
        fromJson(text.str());
    } catch (const std::exception& e) {
        items_.clear();
        return file.string() + ": " + e.what() + " (recent files list ignored)";
    }
    return {};
}

void RecentFiles::save(const fs::path& file) const {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw std::runtime_error(file.parent_path().string() + ": cannot create folder: " + ec.message());
    writeFile(file, toJson());  // atomic: an interrupted write never leaves a torn list
}

// ---- configuration folder ------------------------------------------------------------------------

fs::path configDirectory(const EnvLookup& getenv) {
    // XDG Base Directory spec: a relative $XDG_CONFIG_HOME is invalid and must be ignored.
    if (const char* xdg = getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0') {
        const fs::path p(xdg);
        if (p.is_absolute()) return p / "shadelab";
    }
    if (const char* home = getenv("HOME"); home != nullptr && *home != '\0') {
        return fs::path(home) / ".config" / "shadelab";
    }
    return {};
}

fs::path configDirectory() {
    return configDirectory([](const char* name) -> const char* { return std::getenv(name); });
}

fs::path userPresetsDirectory(const EnvLookup& getenv) {
    // As for the configuration folder: a relative $XDG_DATA_HOME is invalid and ignored.
    if (const char* xdg = getenv("XDG_DATA_HOME"); xdg != nullptr && *xdg != '\0') {
        const fs::path p(xdg);
        if (p.is_absolute()) return p / "shadelab" / "presets";
    }
    if (const char* home = getenv("HOME"); home != nullptr && *home != '\0') {
        return fs::path(home) / ".local" / "share" / "shadelab" / "presets";
    }
    return {};
}

fs::path userPresetsDirectory() {
    return userPresetsDirectory([](const char* name) -> const char* { return std::getenv(name); });
}

}  // namespace shadelab::app
