// preset_write.cpp — the canonical preset writer and the atomic save.
#include "preset_fields.h"

#include "shadelab/file_writer.h"

#include <algorithm>

namespace shadelab {
namespace {

using namespace preset_detail;

Json vec3Json(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

// `convention` decides whether the per-light ambient is written at its default (0): only the "opengl"
// convention uses it, so other presets stay tidy unless a light carries a non-zero value.
Json lightJson(const Light& light, Convention convention) {
    const Light defaults;
    const bool positional = light.type != LightType::Directional;
    const bool directed = light.type != LightType::Point;
    const bool spot = light.type == LightType::Spot;
    Json j = Json::object();
    j["type"] = toString(light.type);
    j["enabled"] = light.enabled;
    // Fields the type does not use are written only when they carry a non-default value (see preset.h).
    if (positional || light.position != defaults.position) j["position"] = vec3Json(light.position);
    if (directed || light.direction != defaults.direction) j["direction"] = vec3Json(light.direction);
    j["color"] = vec3Json(light.color);
    if (convention == Convention::OpenGL || light.ambient != defaults.ambient) j["ambient"] = vec3Json(light.ambient);
    if (positional || light.attenuation != defaults.attenuation) {
        j["attenuation"] = Json::array({light.attenuation.constant, light.attenuation.linear, light.attenuation.quadratic});
    }
    if (spot || light.cutoff_deg != defaults.cutoff_deg) j["cutoff_deg"] = light.cutoff_deg;
    if (spot || light.exponent != defaults.exponent) j["exponent"] = light.exponent;
    if (spot || light.soft_edge_deg != defaults.soft_edge_deg) j["soft_edge_deg"] = light.soft_edge_deg;
    return j;
}

Json materialJson(const Material& m) {
    Json j = {{"ambient", vec3Json(m.ambient)},
              {"diffuse", vec3Json(m.diffuse)},
              {"specular", vec3Json(m.specular)},
              {"shininess", m.shininess}};
    // Optional like a light's unused fields: written only when it differs from the default, so a
    // file without it saves without it.
    if (m.roughness != Material{}.roughness) j["roughness"] = m.roughness;
    if (m.diffuse_map) j["diffuse_map"] = textureMapJson(*m.diffuse_map);
    if (m.specular_map) j["specular_map"] = textureMapJson(*m.specular_map);
    return j;
}

Json meshJson(const MeshDesc& desc) {
    Json mesh = Json::object();
    if (desc.shape == MeshShape::Obj) {
        mesh["obj"] = desc.obj_path;
        if (desc.detail != MeshDesc{}.detail) mesh["detail"] = desc.detail;
    } else {
        mesh["shape"] = toString(desc.shape);
        mesh["detail"] = desc.detail;
        if (!desc.obj_path.empty()) mesh["obj"] = desc.obj_path;
    }
    if (desc.fit) mesh["fit"] = true;
    return mesh;
}

Json transformJson(const Transform& t) {
    return {{"translate", vec3Json(t.translate)}, {"rotate_deg", vec3Json(t.rotate_deg)}, {"scale", vec3Json(t.scale)}};
}

// preset.h: version 1 while the scene fits it and was not read as version 2.
int versionFor(const Scene& scene) {
    const Object& first = scene.objects.front();
    const bool fits_v1 = scene.objects.size() == 1 && first.name.empty() && !first.material.diffuse_map &&
                         !first.material.specular_map;
    return fits_v1 && scene.origin.version != 2 ? 1 : 2;
}

Json sceneJson(const Scene& scene) {
    const int version = versionFor(scene);
    Json j = Json::object();
    j["shadelab"] = version;
    j["name"] = scene.name;
    j["shading"] = toString(scene.shading);
    j["model"] = toString(scene.model);
    if (version == 1) j["material"] = materialJson(scene.objects.front().material);
    j["ambient_light"] = vec3Json(scene.ambient_light);
    j["lights"] = Json::array();
    for (const Light& light : scene.lights) j["lights"].push_back(lightJson(light, scene.options.convention));
    if (version == 1) {
        j["mesh"] = meshJson(scene.objects.front().mesh);
        j["transform"] = transformJson(scene.objects.front().transform);
    } else {
        j["objects"] = Json::array();
        for (const Object& object : scene.objects) {
            j["objects"].push_back({{"name", object.name},
                                    {"mesh", meshJson(object.mesh)},
                                    {"material", materialJson(object.material)},
                                    {"transform", transformJson(object.transform)}});
        }
    }
    j["camera"] = {{"eye", vec3Json(scene.camera.eye)},   {"target", vec3Json(scene.camera.target)},
                   {"up", vec3Json(scene.camera.up)},     {"fov_deg", scene.camera.fov_deg},
                   {"near", scene.camera.near},           {"far", scene.camera.far}};
    if (scene.camera.aspect) j["camera"]["aspect"] = *scene.camera.aspect;
    j["background"] = vec3Json(scene.background);
    j["options"] = {{"energy_normalized", scene.options.energy_normalized},
                    {"specular", toString(scene.options.specular_approx)},
                    {"terms",
                     {{"ambient", scene.options.terms.ambient},
                      {"diffuse", scene.options.terms.diffuse},
                      {"specular", scene.options.terms.specular}}},
                    {"convention", toString(scene.options.convention)},
                    {"local_viewer", scene.options.local_viewer}};
    j["output"] = {{"srgb", scene.srgb_output}};
    return j;
}

bool isScalar(const Json& j) { return !j.is_array() && !j.is_object(); }

// Pretty printer: nlohmann's own indent puts every array element on its own line; here arrays of
// scalars ([r, g, b]) stay on one line. Scalars are dumped by nlohmann, whose floating-point output
// is the shortest text that reads back to the same double (round-trip exact).
void writePretty(const Json& j, int indent, std::string& out) {
    const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
    const std::string closing_pad(static_cast<std::size_t>(indent), ' ');
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& [key, value] : j.items()) {
            if (!first) out += ",\n";
            first = false;
            out += pad + Json(key).dump() + ": ";
            writePretty(value, indent + 2, out);
        }
        out += "\n" + closing_pad + "}";
    } else if (j.is_array()) {
        if (j.empty()) {
            out += "[]";
        } else if (std::all_of(j.begin(), j.end(), isScalar)) {
            out += "[";
            for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
            out += "]";
        } else {
            out += "[\n";
            for (std::size_t i = 0; i < j.size(); ++i) {
                if (i) out += ",\n";
                out += pad;
                writePretty(j[i], indent + 2, out);
            }
            out += "\n" + closing_pad + "]";
        }
    } else {
        out += j.dump();
    }
}

// The only type error dump() raises is a string that is not valid UTF-8 (name or obj path).
[[noreturn]] void failToWrite(const Scene& scene, const nlohmann::json::type_error& error) {
    throw PresetError("cannot write preset \"" + scene.name + "\": " + withoutExceptionTag(error.what()));
}

}  // namespace

std::string presetToJson(const Scene& scene) {
    std::string out;
    try {
        writePretty(sceneJson(scene), 0, out);
    } catch (const nlohmann::json::type_error& error) {
        failToWrite(scene, error);
    }
    out += '\n';
    return out;
}

std::string presetToCompactJson(const Scene& scene) {
    try {
        return sceneJson(scene).dump();
    } catch (const nlohmann::json::type_error& error) {
        failToWrite(scene, error);
    }
}

void savePreset(const Scene& scene, const std::filesystem::path& path) {
    const std::string text = presetToJson(scene);

    // Refuse to write a file that loadPreset would refuse. The OBJ file is not checked: a relative
    // path is relative to the preset's folder, which may be created or filled later.
    try {
        ReadContext context;
        context.check_obj_file = false;
        parseWith(text, std::move(context), "scene");
    } catch (const PresetError& error) {
        throw PresetError("cannot save preset " + path.string() + ": the scene is invalid: " + error.what());
    }

    // The one writer: atomic for a file (through a symlink to its target), in place for a FIFO.
    try {
        writeFile(path, text);
    } catch (const WriteError& error) {
        throw PresetError("cannot save preset " + path.string() + ": " + error.reason());
    }
}

}  // namespace shadelab
