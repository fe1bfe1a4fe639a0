// preset_maps.cpp — a material's texture maps in presets: reading, checking the files, writing.
#include "preset_fields.h"

#include "shadelab/mesh.h"
#include "shadelab/mesh_fit.h"
#include "shadelab/texture.h"

namespace shadelab::preset_detail {
namespace {

constexpr std::initializer_list<Wrap> kWraps{Wrap::Repeat, Wrap::Clamp, Wrap::Mirror};
constexpr std::initializer_list<Filter> kFilters{Filter::Nearest, Filter::Linear, Filter::Trilinear};

glm::dvec2 readVec2(const Json& value, const std::string& path) {
    if (!value.is_array() || value.size() != 2) fail(path, "expected an array of 2 numbers, got " + describe(value));
    return {readNumber(value[0], path + "[0]"), readNumber(value[1], path + "[1]")};
}

Json vec2Json(const glm::dvec2& v) { return Json::array({v.x, v.y}); }

// The file a map names, as the reader resolves it (the preset's folder, else the working directory).
fs::path resolvedMapFile(const std::string& file, const ReadContext& context) {
    const fs::path path(file);
    if (path.is_absolute()) return path;
    std::error_code error;
    const fs::path base = context.base_dir.empty() ? fs::current_path(error) : context.base_dir;
    return (base / path).lexically_normal();
}

}  // namespace

TextureMap readTextureMap(const Json& value, const std::string& path, ReadContext& context, TextureEncoding encoding) {
    TextureMap map;
    std::string file_field = path;  // where the file is named: the map itself in the short form
    if (value.is_string()) {
        // The short form most tools write first: the file alone, every other field at its default.
        map.path = readString(value, path);
        map.form.file_name_only = true;
    } else {
        if (!value.is_object()) fail(path, "expected a file name or an object, got " + describe(value));
        ObjectReader object(value, path, context);
        file_field = object.pathOf("file");
        map.path = readString(object.require("file", "a map names its image file (PNG or JPEG)"), file_field);
        if (const Json* v = object.find("uv_scale")) map.uv_scale = readVec2(*v, object.pathOf("uv_scale"));
        if (const Json* v = object.find("uv_offset")) map.uv_offset = readVec2(*v, object.pathOf("uv_offset"));
        if (const Json* v = object.find("wrap")) map.wrap = readEnum(*v, object.pathOf("wrap"), kWraps);
        if (const Json* v = object.find("filter")) map.filter = readEnum(*v, object.pathOf("filter"), kFilters);
        object.warnAboutUnknownKeys();
    }
    if (map.path.empty()) fail(file_field, "must name an image file, got \"\"");
    if (context.check_obj_file) {
        // Read and decode now, so a bad file is refused with its field rather than at the first draw.
        try {
            (void)loadTexture(resolvedMapFile(map.path, context), encoding, map.path);
        } catch (const TextureError& error) {
            fail(path, error.what());
        }
    }
    return map;
}

void checkMapsHaveUvs(const Object& object, const std::string& path, const ReadContext& context,
                      const fs::path& resolved_obj) {
    const Material& m = object.material;
    if ((!m.diffuse_map && !m.specular_map) || !context.check_obj_file) return;
    MeshData mesh;
    try {
        mesh = buildObjectMesh(object.mesh, resolved_obj);
    } catch (const MeshError&) {
        return;  // the mesh's own problem is reported where the mesh is built, with its file and line
    }
    const std::string refusal = mapUvRefusal(mesh);
    if (refusal.empty()) return;
    const char* key = m.diffuse_map ? "diffuse_map" : "specular_map";
    fail(joinPath(joinPath(path, "material"), key), refusal);
}

Json textureMapJson(const TextureMap& map) {
    // The short form while the map still says nothing but its file (TextureMap's == ignores the form).
    if (map.form.file_name_only && map == TextureMap{map.path}) return map.path;
    Json j = {{"file", map.path},
              {"uv_scale", vec2Json(map.uv_scale)},
              {"uv_offset", vec2Json(map.uv_offset)},
              {"wrap", toString(map.wrap)}};
    if (map.filter) j["filter"] = toString(*map.filter);
    return j;
}

}  // namespace shadelab::preset_detail
