// code_export.cpp — the scene as GLSL uniform declarations and as a C++ initialiser.
//
// Both exporters walk the Scene in the order of scene.h and name each value's field path as the
// preset messages do ("lights[1].color"), so a value that cannot be written is reported where it is.
#include "shadelab/code_export.h"

#include "shadelab/lighting_models.h"
#include "shadelab/materials.h"

#include "shadelab/number_format.h"
#include "shadelab/reference.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace shadelab {

std::string exportNumber(double value, std::string_view field) {
    if (!std::isfinite(value)) {
        throw CodeExportError(std::string(field) + ": " + (std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf") +
                              " is not a finite number, so it has no literal");
    }
    std::string text = formatRoundTrip(value);
    // "1" would be an int literal in both languages; GLSL would then refuse `float x = 1` in some
    // contexts and C++ would narrow nothing but read differently to a person. Keep it a float.
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

namespace {

std::string indexed(std::string_view base, std::size_t i, std::string_view field) {
    return std::string(base) + "[" + std::to_string(i) + "]." + std::string(field);
}

// ---- GLSL ----------------------------------------------------------------------------------------

std::string glslVec3(const Vec3& v, std::string_view field) {
    return "vec3(" + exportNumber(v.x, field) + ", " + exportNumber(v.y, field) + ", " + exportNumber(v.z, field) + ")";
}

std::string glslBool(bool b) { return b ? "true" : "false"; }

// The exported GLSL's constant for a lighting model: its key in upper case, '-' as '_'
// ("blinn-phong" -> SHADELAB_BLINN_PHONG); its value is the model's place in lightingModels().
std::string glslModelConstant(const LightingModelInfo& model) {
    std::string out = "SHADELAB_";
    for (const char* c = model.key; *c != '\0'; ++c)
        out += *c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
    return out;
}

// GLSL source is ASCII; a comment holding the scene's name keeps printable ASCII only.
std::string asciiComment(const std::string& text) {
    std::string out;
    for (unsigned char c : text) out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
    return out;
}

int glslLightType(LightType type) {
    switch (type) {
        case LightType::Directional: return 0;
        case LightType::Point: return 1;
        case LightType::Spot: return 2;
    }
    return 0;
}

int glslApprox(SpecularApprox approx) {
    switch (approx) {
        case SpecularApprox::Pow: return 0;
        case SpecularApprox::Schlick: return 1;
        case SpecularApprox::SphericalGaussian: return 2;
    }
    return 0;
}

// ---- C++ -----------------------------------------------------------------------------------------

std::string cppVec3(const Vec3& v, std::string_view field) {
    return "shadelab::Vec3{" + exportNumber(v.x, field) + ", " + exportNumber(v.y, field) + ", " +
           exportNumber(v.z, field) + "}";
}

std::string cppBool(bool b) { return b ? "true" : "false"; }

// A narrow string literal holding exactly the bytes of `text`. Control bytes become three-digit
// octal escapes (which, unlike \x, cannot swallow the digits that follow); UTF-8 passes through, as
// the compilers read source files as UTF-8.
std::string cppString(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\%03o", c);
            out += escape;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

// The C++ enumerator of `value`: its preset name (toString, scene.h and texture_map.h) in PascalCase,
// which is how every enumerator the export writes is spelled: "blinn-phong" ->
// shadelab::LightingModel::BlinnPhong, "spherical-gaussian" -> shadelab::SpecularApprox::SphericalGaussian.
// The export's compile test (tests/instruments/code_export) builds every value of every such enum.
template <typename Enum>
std::string cppEnum(const char* type, Enum value) {
    std::string out = std::string("shadelab::") + type + "::";
    bool word_start = true;
    for (const char* c = toString(value); *c != '\0'; ++c) {
        if (*c == '-') {
            word_start = true;
            continue;
        }
        out += word_start && *c >= 'a' && *c <= 'z' ? static_cast<char>(*c - 'a' + 'A') : *c;
        word_start = false;
    }
    return out;
}

// A material's map as a C++ expression: std::nullopt, or the TextureMap with every field (the filter
// where the map names one).
std::string cppMap(const std::optional<TextureMap>& map, const std::string& field) {
    if (!map) return "std::nullopt";
    auto vec2 = [&](const glm::dvec2& v, const char* name) {
        return "glm::dvec2{" + exportNumber(v.x, field + "." + name + "[0]") + ", " +
               exportNumber(v.y, field + "." + name + "[1]") + "}";
    };
    return "shadelab::TextureMap{.path = " + cppString(map->path) + ", .uv_scale = " + vec2(map->uv_scale, "uv_scale") +
           ", .uv_offset = " + vec2(map->uv_offset, "uv_offset") + ", .wrap = " + cppEnum("Wrap", map->wrap) +
           (map->filter ? ", .filter = " + cppEnum("Filter", *map->filter) : std::string()) + "}";
}

bool isIdentifier(std::string_view name) {
    if (name.empty() || (name[0] >= '0' && name[0] <= '9')) return false;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        if (!ok) return false;
    }
    return true;
}

}  // namespace

std::string exportGlsl(const Scene& scene) {
    std::string out;
    auto line = [&out](const std::string& text) { out += text + "\n"; };
    const Material& m = firstMaterial(scene);  // the uniforms: the first object's; the arrays below: every object's
    const LightingModelInfo& model = info(scene.model);

    line("// shadelab scene \"" + asciiComment(scene.name) + "\"");
    line(std::string("// lighting model: ") + model.name + ", " + model.formula_ascii +
         "; shading: " + toString(scene.shading) + " (shadelab builds one shader variant per shading model)");
    line("// Uniforms with initialisers (GLSL 4.10): the values below are the scene's; setting a uniform");
    line("// from the application overrides its initialiser. Colours are linear RGB, positions world space,");
    line("// and a light's direction is the way the light travels (l = -direction for a directional light).");
    std::string energy_factors;
    for (const LightingModelInfo& m : lightingModels()) {
        line("const int " + glslModelConstant(m) + " = " + std::to_string(static_cast<int>(m.id)) + ";");
        if (m.energy_factor) energy_factors += (energy_factors.empty() ? "" : " or ") + std::string(m.energy_formula_ascii) + " for " + m.name;
    }
    line("uniform int u_lighting_model = " + glslModelConstant(model) + ";");
    line("uniform vec3 u_ka = " + glslVec3(m.ambient, "material.ambient") + ";  // k_a, ambient reflectance");
    line("uniform vec3 u_kd = " + glslVec3(m.diffuse, "material.diffuse") + ";  // k_d, diffuse reflectance");
    line("uniform vec3 u_ks = " + glslVec3(m.specular, "material.specular") + ";  // k_s, specular reflectance");
    const bool shininess_model = model.parameter == &Material::shininess;
    line("uniform float u_shininess = " + exportNumber(m.shininess, "material.shininess") + ";  // " +
         (shininess_model ? model.shininess_ascii : "alpha (Phong) or beta (Blinn-Phong)"));
    line("uniform float u_roughness = " + exportNumber(m.roughness, "material.roughness") +
         ";  // r of the microfacet models, alpha = r^2");
    line("uniform vec3 u_ambient_light = " + glslVec3(scene.ambient_light, "ambient_light") + ";  // I_a");
    line("uniform bool u_energy_normalized = " + glslBool(scene.options.energy_normalized) + ";  // lobe times " +
         energy_factors);
    line("uniform int u_specular_approx = " + std::to_string(glslApprox(scene.options.specular_approx)) +
         ";  // 0 pow, 1 Schlick, 2 spherical Gaussian");
    line("uniform bool u_term_ambient = " + glslBool(scene.options.terms.ambient) + ";");
    line("uniform bool u_term_diffuse = " + glslBool(scene.options.terms.diffuse) + ";");
    line("uniform bool u_term_specular = " + glslBool(scene.options.terms.specular) + ";");

    // Every object's material, for a scene of several objects (the material chart's 24): constant
    // arrays in scene.objects order, each entry named in a comment, so a shader (or the application,
    // setting u_ka ... u_shininess from entry i before drawing object i) has all of them.
    const std::size_t objects = scene.objects.size();
    if (objects > 0) {
        const std::string count = std::to_string(objects);
        line("");
        line("// Materials of the scene's objects, in order; u_ka ... u_shininess above hold object 0's. To draw");
        line("// object i, set them from entry i (or index these arrays with a uniform int of your own).");
        line("const int SHADELAB_OBJECT_COUNT = " + count + ";");
        for (std::size_t i = 0; i < objects; ++i) {
            const Object& object = scene.objects[i];
            std::string library = "custom";
            for (const NamedMaterial& entry : materialLibrary())
                if (entry.material == object.material) library = std::string(entry.name);
            line("// [" + std::to_string(i) + "] \"" + asciiComment(object.name) + "\": " + asciiComment(library));
        }
        auto objectArray = [&](const char* type, const char* name, const std::function<std::string(std::size_t)>& value) {
            std::string text = std::string("const ") + type + " " + name + "[" + count + "] = " + type + "[" + count + "](";
            for (std::size_t i = 0; i < objects; ++i) text += (i ? ", " : "") + value(i);
            line(text + ");");
        };
        const auto& o = scene.objects;
        objectArray("vec3", "SHADELAB_OBJECT_KA", [&](std::size_t i) { return glslVec3(o[i].material.ambient, indexed("objects", i, "material.ambient")); });
        objectArray("vec3", "SHADELAB_OBJECT_KD", [&](std::size_t i) { return glslVec3(o[i].material.diffuse, indexed("objects", i, "material.diffuse")); });
        objectArray("vec3", "SHADELAB_OBJECT_KS", [&](std::size_t i) { return glslVec3(o[i].material.specular, indexed("objects", i, "material.specular")); });
        objectArray("float", "SHADELAB_OBJECT_SHININESS",
                    [&](std::size_t i) { return exportNumber(o[i].material.shininess, indexed("objects", i, "material.shininess")); });
    }

    const std::size_t n = scene.lights.size();
    line("");
    line("// Lights. u_light_type: 0 directional, 1 point, 2 spot. Attenuation A(d) = a + b*d + c*d*d as");
    line("// vec3(a, b, c) (point and spot only). Spot: factor (cos angle)^exponent inside the cone of half-angle");
    line("// cutoff_deg, times a smooth ramp over the outer soft_edge_deg; compare cosines in the shader.");
    line("const int SHADELAB_LIGHT_COUNT = " + std::to_string(n) + ";");
    if (n == 0) {
        line("// (no lights: the light arrays are left out, GLSL has no zero-length arrays)");
        return out;
    }
    const std::string size = std::to_string(n);
    // One array per field: "uniform <type> <name>[N] = <type>[N](v0, v1, ...);"
    auto array = [&](const char* type, const char* name, const std::function<std::string(std::size_t)>& value) {
        std::string text = std::string("uniform ") + type + " " + name + "[" + size + "] = " + type + "[" + size + "](";
        for (std::size_t i = 0; i < n; ++i) text += (i ? ", " : "") + value(i);
        line(text + ");");
    };
    const auto& lights = scene.lights;
    array("int", "u_light_type", [&](std::size_t i) { return std::to_string(glslLightType(lights[i].type)); });
    array("bool", "u_light_enabled", [&](std::size_t i) { return glslBool(lights[i].enabled); });
    array("vec3", "u_light_position",
          [&](std::size_t i) { return glslVec3(lights[i].position, indexed("lights", i, "position")); });
    array("vec3", "u_light_direction",
          [&](std::size_t i) { return glslVec3(lights[i].direction, indexed("lights", i, "direction")); });
    array("vec3", "u_light_color", [&](std::size_t i) { return glslVec3(lights[i].color, indexed("lights", i, "color")); });
    array("vec3", "u_light_attenuation", [&](std::size_t i) {
        const Attenuation& a = lights[i].attenuation;
        return glslVec3(Vec3{a.constant, a.linear, a.quadratic}, indexed("lights", i, "attenuation"));
    });
    array("float", "u_light_cutoff_deg",
          [&](std::size_t i) { return exportNumber(lights[i].cutoff_deg, indexed("lights", i, "cutoff_deg")); });
    array("float", "u_light_exponent",
          [&](std::size_t i) { return exportNumber(lights[i].exponent, indexed("lights", i, "exponent")); });
    array("float", "u_light_soft_edge_deg",
          [&](std::size_t i) { return exportNumber(lights[i].soft_edge_deg, indexed("lights", i, "soft_edge_deg")); });
    return out;
}

std::string exportCpp(const Scene& scene, std::string_view variable) {
    if (!isIdentifier(variable))
        throw CodeExportError("variable: \"" + std::string(variable) + "\" is not a C++ identifier");
    const Camera& c = scene.camera;
    const Options& o = scene.options;
    std::string out;
    auto line = [&out](const std::string& text) { out += text + "\n"; };

    line("// shadelab scene as C++20 (designated initialisers, every field in scene.h's order).");
    line("// Needs #include \"shadelab/scene.h\"; the values are exact (shortest round-trip literals).");
    line("shadelab::Scene " + std::string(variable) + "{");
    line("    .name = " + cppString(scene.name) + ",");
    line(std::string("    .shading = ") + cppEnum("ShadingModel", scene.shading) + ",");
    line(std::string("    .model = ") + cppEnum("LightingModel", scene.model) + ",");
    line("    .ambient_light = " + cppVec3(scene.ambient_light, "ambient_light") + ",");
    if (scene.lights.empty()) {
        line("    .lights = {},");
    } else {
        line("    .lights = {");
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& l = scene.lights[i];
            const Attenuation& a = l.attenuation;
            line(std::string("        shadelab::Light{.type = ") + cppEnum("LightType", l.type) + ",");
            line("                        .enabled = " + cppBool(l.enabled) + ",");
            line("                        .position = " + cppVec3(l.position, indexed("lights", i, "position")) + ",");
            line("                        .direction = " + cppVec3(l.direction, indexed("lights", i, "direction")) + ",");
            line("                        .color = " + cppVec3(l.color, indexed("lights", i, "color")) + ",");
            const std::string field = indexed("lights", i, "attenuation");
            line("                        .attenuation = {.constant = " + exportNumber(a.constant, field) +
                 ", .linear = " + exportNumber(a.linear, field) + ", .quadratic = " + exportNumber(a.quadratic, field) +
                 "},");
            line("                        .cutoff_deg = " + exportNumber(l.cutoff_deg, indexed("lights", i, "cutoff_deg")) +
                 ",");
            line("                        .exponent = " + exportNumber(l.exponent, indexed("lights", i, "exponent")) + ",");
            line("                        .soft_edge_deg = " +
                 exportNumber(l.soft_edge_deg, indexed("lights", i, "soft_edge_deg")) + "},");
        }
        line("    },");
    }
    line("    .objects = {");
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const Material& m = object.material;
        const Transform& t = object.transform;
        auto field = [i](const char* name) { return indexed("objects", i, name); };
        line("        shadelab::Object{.name = " + cppString(object.name) + ",");
        line(std::string("                         .mesh = {.shape = ") + cppEnum("MeshShape", object.mesh.shape) +
             ", .detail = " + std::to_string(object.mesh.detail) + ", .obj_path = " + cppString(object.mesh.obj_path) +
             ", .fit = " + cppBool(object.mesh.fit) + "},");
        line("                         .material = {.ambient = " + cppVec3(m.ambient, field("material.ambient")) + ",");
        line("                                      .diffuse = " + cppVec3(m.diffuse, field("material.diffuse")) + ",");
        line("                                      .specular = " + cppVec3(m.specular, field("material.specular")) + ",");
        line("                                      .shininess = " + exportNumber(m.shininess, field("material.shininess")) +
             ",");
        line("                                      .roughness = " + exportNumber(m.roughness, field("material.roughness")) +
             ",");
        line("                                      .diffuse_map = " + cppMap(m.diffuse_map, field("material.diffuse_map")) + ",");
        line("                                      .specular_map = " + cppMap(m.specular_map, field("material.specular_map")) +
             "},");
        line("                         .transform = {.translate = " + cppVec3(t.translate, field("transform.translate")) + ",");
        line("                                       .rotate_deg = " + cppVec3(t.rotate_deg, field("transform.rotate_deg")) + ",");
        line("                                       .scale = " + cppVec3(t.scale, field("transform.scale")) + "}},");
    }
    line("    },");
    line("    .camera = {.eye = " + cppVec3(c.eye, "camera.eye") + ",");
    line("               .target = " + cppVec3(c.target, "camera.target") + ",");
    line("               .up = " + cppVec3(c.up, "camera.up") + ",");
    line("               .fov_deg = " + exportNumber(c.fov_deg, "camera.fov_deg") + ",");
    line("               .near = " + exportNumber(c.near, "camera.near") + ",");
    line("               .far = " + exportNumber(c.far, "camera.far") + ",");
    line("               .aspect = " + (c.aspect ? exportNumber(*c.aspect, "camera.aspect") : std::string("std::nullopt")) + "},");
    line("    .background = " + cppVec3(scene.background, "background") + ",");
    line("    .options = {.energy_normalized = " + cppBool(o.energy_normalized) + ",");
    line(std::string("                .specular_approx = ") + cppEnum("SpecularApprox", o.specular_approx) + ",");
    line("                .terms = {.ambient = " + cppBool(o.terms.ambient) + ", .diffuse = " + cppBool(o.terms.diffuse) +
         ", .specular = " + cppBool(o.terms.specular) + "}},");
    line("    .srgb_output = " + cppBool(scene.srgb_output) + ",");
    line("};");
    return out;
}

}  // namespace shadelab
