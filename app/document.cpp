#include "document.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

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

void Document::reset(const Scene& scene, const fs::path& path) {
    saved_ = scene;
    path_ = absoluteNormal(path);
}

void Document::markSaved(const Scene& scene, const fs::path& path) { reset(scene, path); }

fs::path Document::baseDirectory() const {
    if (hasPath()) return path_.parent_path();
    std::error_code ec;
    fs::path cwd = fs::current_path(ec);
    return ec ? fs::path{} : cwd;
}

std::string Document::windowTitle(const Scene& current) const {
    std::string title = current.name.empty() ? std::string("untitled") : current.name;
    if (hasPath()) title += " (" + path_.filename().string() + ")";
    if (isModified(current)) title += " \u2014 modified";
    title += " \u2014 shadelab";
    return title;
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
    if (obj.is_absolute()) return mesh;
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
    // Write next to the target and rename over it, so an interrupted write never leaves a torn list.
    const fs::path temp = file.string() + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << toJson();
        out.flush();
        if (!out) {
            fs::remove(temp, ec);
            throw std::runtime_error(file.string() + ": cannot write recent files list");
        }
    }
    fs::rename(temp, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw std::runtime_error(file.string() + ": cannot replace recent files list: " + ec.message());
    }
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

}  // namespace shadelab::app
