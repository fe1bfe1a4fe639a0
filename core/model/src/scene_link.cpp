// scene_link.cpp — a scene as a link and back (scene_link.h): the URL's parameters, the files a link
// may name, and the preset loader on the payload's JSON.
#include "shadelab/scene_link.h"

#include "preset_fields.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
    return text;
}

bool startsWith(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// "%5B" -> '['. `part` names the parameter in messages.
std::string percentDecoded(std::string_view text, const std::string& part) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        const int high = i + 1 < text.size() ? hexValue(text[i + 1]) : -1;
        const int low = i + 2 < text.size() ? hexValue(text[i + 2]) : -1;
        if (high < 0 || low < 0) {
            throw LinkError("link parameter " + part + ": '%' at position " + std::to_string(i + 1) +
                            " is not followed by two hexadecimal digits (a percent escape such as %5B)");
        }
        out += static_cast<char>(high * 16 + low);
        i += 2;
    }
    return out;
}

void readParameters(std::string_view text, LinkParameters& out) {
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('&', start), text.size());
        const std::string_view parameter = text.substr(start, end - start);
        start = end + 1;
        if (parameter.empty()) continue;
        const std::size_t equals = parameter.find('=');
        const std::string quoted = "\"" + std::string(parameter.substr(0, 40)) + (parameter.size() > 40 ? "…" : "") + "\"";
        if (equals == std::string_view::npos || equals == 0) {
            throw LinkError("link parameter " + quoted + ": expected NAME=VALUE (scene=..., preset=NAME or a field "
                            "such as material.shininess=64)");
        }
        const std::string name = percentDecoded(parameter.substr(0, equals), quoted);
        std::string value = percentDecoded(parameter.substr(equals + 1), quoted);
        std::optional<std::string>* slot = name == kSceneParameter ? &out.scene : name == kPresetParameter ? &out.preset : nullptr;
        const bool page = std::find(kPageParameters.begin(), kPageParameters.end(), name) != kPageParameters.end();
        if (page) {
            out.page.emplace_back(name, std::move(value));
        } else if (slot == nullptr) {
            out.fields.emplace_back(name, std::move(value));
        } else if (*slot) {
            throw LinkError("link parameter " + name + "= is given twice; a link names one " + name);
        } else {
            *slot = std::move(value);
        }
    }
}

// A file of the scene as the link names it: FOLDER/NAME when `file` lies directly in examples_dir/FOLDER.
std::optional<std::string> travelName(const fs::path& file, const fs::path& examples_dir, std::string_view folder) {
    if (file.empty() || examples_dir.empty()) return std::nullopt;
    const fs::path relative = file.lexically_normal().lexically_relative(examples_dir.lexically_normal());
    const auto parts = std::distance(relative.begin(), relative.end());
    if (parts != 2 || *relative.begin() != fs::path(folder)) return std::nullopt;
    const std::string name = relative.filename().string();
    if (name.empty() || name == "." || name == "..") return std::nullopt;
    return std::string(folder) + "/" + name;
}

// Whether a path read from a link is FOLDER/NAME with a plain NAME (no '/', '\\', "..", nor a leading '.').
bool isTravelName(const std::string& path, std::string_view folder) {
    if (!startsWith(path, folder) || path.size() <= folder.size() + 1 || path[folder.size()] != '/') return false;
    const std::string name = path.substr(folder.size() + 1);
    return name.front() != '.' && name.find_first_of("/\\") == std::string::npos;
}

void checkTravelName(const std::string& path, const std::string& field, std::string_view folder) {
    if (isTravelName(path, folder)) return;
    throw LinkError("link: " + field + ": a link names only the examples' own files (" + std::string(folder) +
                    "/NAME), got " + preset_detail::describe(preset_detail::Json(path)));
}

const std::pair<const char*, std::optional<TextureMap> Material::*> kMaps[] = {
    {"diffuse_map", &Material::diffuse_map}, {"specular_map", &Material::specular_map}};

}  // namespace

std::string webSiteUrl() {
    const char* value = std::getenv(kWebUrlVariable);
    return value != nullptr && *value != '\0' ? std::string(value) : std::string(kDefaultWebUrl);
}

SceneLink makeSceneLink(const Scene& scene, const ResolvedObjs& files, const fs::path& examples_dir, std::string_view site) {
    SceneLink link;
    Scene travelling = scene;
    for (std::size_t i = 0; i < travelling.objects.size(); ++i) {
        Object& object = travelling.objects[i];
        const std::string path = "objects[" + std::to_string(i) + "]";
        MeshDesc& mesh = object.mesh;
        if (!mesh.obj_path.empty()) {
            fs::path file = mesh.shape == MeshShape::Obj ? files.at(i) : fs::path{};
            if (file.empty()) file = files.texture(mesh.obj_path);  // the same folder rule as a map's
            const auto name = travelName(file, examples_dir, kLinkModelsFolder);
            if (name) {
                mesh.obj_path = *name;
            } else if (mesh.shape == MeshShape::Obj) {
                link.local_files.push_back({path + ".mesh.obj", file});
            } else {
                mesh.obj_path.clear();
            }
        }
        for (const auto& [key, member] : kMaps) {
            std::optional<TextureMap>& map = object.material.*member;
            if (!map) continue;
            const fs::path file = files.texture(map->path);
            if (const auto name = travelName(file, examples_dir, kLinkTexturesFolder)) {
                map->path = *name;
            } else {
                link.local_files.push_back({path + ".material." + key, file});
            }
        }
    }
    if (!link.local_files.empty()) return link;
    const std::string json = presetToCompactJson(travelling);
    const std::string payload = encodeScenePayload(json);
    link.json_bytes = json.size();
    link.format = payload.front();
    std::string url(site);
    if (url.empty() || url.back() != '/') url += '/';
    url += std::string(kLinkPage) + "#" + std::string(kSceneParameter) + "=" + payload;
    if (url.size() > kMaxLinkChars) {
        throw LinkError("the scene's link would be " + std::to_string(url.size()) + " characters, over the limit of " +
                        std::to_string(kMaxLinkChars) + "; save the scene as a file instead");
    }
    link.url = std::move(url);
    return link;
}

bool looksLikeLink(std::string_view text) {
    text = trimmed(text);
    for (std::string_view start : {"http://", "https://", "#", "?"})
        if (startsWith(text, start)) return true;
    return startsWith(text, std::string(kSceneParameter) + "=") || startsWith(text, std::string(kPresetParameter) + "=");
}

LinkParameters parseLinkParameters(std::string_view link) {
    if (link.size() > kMaxLinkChars) {
        throw LinkError("the link is " + std::to_string(link.size()) + " characters long, over the limit of " +
                        std::to_string(kMaxLinkChars));
    }
    link = trimmed(link);
    if (link.empty()) throw LinkError("the link is empty");
    for (std::size_t i = 0; i < link.size(); ++i) {
        if (isSpace(link[i])) {
            throw LinkError("the link holds whitespace at position " + std::to_string(i + 1) +
                            " (was it broken across lines?)");
        }
    }
    const std::size_t hash = link.find('#');
    if (const std::size_t second = link.find('#', hash == std::string_view::npos ? hash : hash + 1);
        second != std::string_view::npos) {
        throw LinkError("the link holds a second '#' at position " + std::to_string(second + 1) +
                        ": it was pasted twice, or two links ran together");
    }
    const std::size_t question = link.substr(0, hash).find('?');
    LinkParameters out;
    if (hash == std::string_view::npos && question == std::string_view::npos) {
        if (looksLikeLink(link) && !startsWith(link, "http")) {
            readParameters(link, out);
            return out;
        }
        throw LinkError("the link \"" + std::string(link.substr(0, 60)) + "\" has no '#scene=...' nor '?preset=...'");
    }
    if (question != std::string_view::npos) {
        readParameters(link.substr(question + 1, hash == std::string_view::npos ? std::string_view::npos : hash - question - 1), out);
    }
    if (hash != std::string_view::npos) readParameters(link.substr(hash + 1), out);
    return out;
}

fs::path linkPresetPath(const std::string& name, const fs::path& examples_dir) {
    std::string file = name;
    const std::string suffix = ".json";
    if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0)
        file.resize(file.size() - suffix.size());
    const std::string quoted = "preset=" + name.substr(0, 80);
    if (file.empty()) throw LinkError("link parameter " + quoted + ": no preset name");
    std::size_t start = 0;
    while (start <= file.size()) {
        const std::size_t end = std::min(file.find('/', start), file.size());
        const std::string part = file.substr(start, end - start);
        if (part.empty() || part == "." || part == "..") {
            throw LinkError("link parameter " + quoted + ": \"" + part + "\" is not a folder or preset name (a preset "
                            "is named inside the examples, e.g. lecture/03-plus-specular)");
        }
        for (const char c : part) {
            if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '-' && c != '_' && c != '.') {
                throw LinkError("link parameter " + quoted + ": '" + std::string(1, c) +
                                "' is not allowed in a preset name (A-Z, a-z, 0-9, '-', '_', '.' and '/')");
            }
        }
        start = end + 1;
    }
    return examples_dir / (file + suffix);
}

LoadedPreset loadScenePayload(std::string_view payload, const fs::path& examples_dir) {
    const std::string json = decodeScenePayload(payload);
    const std::string source = "link";
    // First without touching any file: the scene's file names must be the examples' own.
    preset_detail::ReadContext names_only;
    names_only.check_obj_file = false;
    Scene scene;
    try {
        scene = preset_detail::parseWith(json, std::move(names_only), source).scene;
    } catch (const PresetError& error) {
        throw LinkError(error.what());
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const std::string path = "objects[" + std::to_string(i) + "]";
        if (!object.mesh.obj_path.empty()) checkTravelName(object.mesh.obj_path, path + ".mesh.obj", kLinkModelsFolder);
        for (const auto& [key, member] : kMaps) {
            const std::optional<TextureMap>& map = object.material.*member;
            if (map) checkTravelName(map->path, path + ".material." + key, kLinkTexturesFolder);
        }
    }
    try {
        return parsePreset(json, examples_dir, source);
    } catch (const PresetError& error) {
        throw LinkError(error.what());
    }
}

}  // namespace shadelab
