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
    ObjectReader object(value, path, context);
    TextureMap map;
    map.path = readString(object.require("file", "a map names its image file (PNG or JPEG)"), object.pathOf("file"));
    if (map.path.empty()) fail(object.pathOf("file"), "must name an image file, got \"\"");
    if (const Json* v = object.find("uv_scale")) map.uv_scale = readVec2(*v, object.pathOf("uv_scale"));
    if (const Json* v = object.find("uv_offset")) map.uv_offset = readVec2(*v, object.pathOf("uv_offset"));
    if (const Json* v = object.find("wrap")) map.wrap = readEnum(*v, object.pathOf("wrap"), kWraps);
    if (const Json* v = object.find("filter")) map.filter = readEnum(*v, object.pathOf("filter"), kFilters);
    object.warnAboutUnknownKeys();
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
    if ((!m.diffuse_map && !m.specular_map) || !context.check_obj_file || context.obj_problem) return;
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
    return {{"file", map.path},
            {"uv_scale", vec2Json(map.uv_scale)},
            {"uv_offset", vec2Json(map.uv_offset)},
            {"wrap", toString(map.wrap)},
            {"filter", toString(map.filter)}};
}

}  // namespace shadelab::preset_detail
