// shader_variant.cpp — variant keys, their #defines, shader libraries and stage assembly.
#include "shader_variant.h"

#include "shadelab/embedded_shaders.h"
#include "shadelab/gl_profile.h"
#include "shadelab/gl_interface.h"
#include "shadelab/lighting_models.h"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace shadelab::gl {

VariantKey VariantKey::normalized() const {
    VariantKey k = *this;
    // Capture only exists for the vertex-lit pipelines.
    if (k.shading == ShadingModel::Phong) k.capture_vertices = false;
    // Phong shading has no per-vertex colours; capture reads both sides.
    if (k.shading == ShadingModel::Phong || k.capture_vertices || k.generic) k.one_sided = false;
    if (k.capture_vertices) k.constant_color = false;
    if (k.capture_vertices) k.diffuse_map = k.specular_map = false;
    // Only colour written to a display is encoded; debug and captured values stay linear.
    if (k.capture_vertices || k.debug_outputs) k.encode_srgb = false;
    if (k.generic) {
        // Everything below is a uniform in the generic program; only the structure stays in the key.
        const VariantKey structural{.shading = k.shading,
                                    .model = LightingModel::Phong,
                                    .specular_approx = SpecularApprox::Pow,
                                    .energy_normalized = false,
                                    .attenuation = false,
                                    .ambient = false,
                                    .diffuse = false,
                                    .specular = false,
                                    .directional_lights = 0,
                                    .point_lights = 0,
                                    .spot_lights = 0,
                                    .generic = true,
                                    .debug_outputs = k.debug_outputs,
                                    .capture_vertices = k.capture_vertices,
                                    .constant_color = k.constant_color,
                                    .diffuse_map = k.diffuse_map,
                                    .specular_map = k.specular_map,
                                    .encode_srgb = k.encode_srgb};
        return structural;
    }
    if (!k.specular) {
        k.model = LightingModel::Phong;
        k.specular_approx = SpecularApprox::Pow;
        k.energy_normalized = false;
    }
    if (k.point_lights == 0 && k.spot_lights == 0) k.attenuation = false;
    // The conventions differ in the specular gate (and, for OpenGL, the view vector), the spot cone
    // and the per-light ambient term; a program with none of these is the same under all three.
    const bool has_lights = k.directional_lights + k.point_lights + k.spot_lights > 0;
    if (k.convention != Convention::OpenGL || !has_lights) k.light_ambient = false;
    if (k.convention != Convention::OpenGL || !has_lights || !k.specular) k.local_viewer = true;
    const bool convention_matters = (has_lights && k.specular) || k.spot_lights > 0 || k.light_ambient;
    if (!convention_matters) k.convention = Convention::Lecture;
    return k;
}

std::uint64_t VariantKey::bits() const {
    const VariantKey k = normalized();
    auto count = [](int n) {
        if (n < 0 || n > gl_interface::kMaxLights)
            throw std::invalid_argument("VariantKey: a light count must be in 0.." +
                                        std::to_string(gl_interface::kMaxLights) + ", got " + std::to_string(n));
        return static_cast<std::uint64_t>(n);
    };
    const auto model = static_cast<std::size_t>(k.model);
    if (model >= kMaxLightingModels)
        throw std::invalid_argument("VariantKey: room for " + std::to_string(kMaxLightingModels) +
                                    " lighting models, got model " + std::to_string(model));
    using Bits = std::uint64_t;
    Bits b = 0;
    b |= static_cast<Bits>(k.shading);                 // bits 0-1
    b |= static_cast<Bits>(model) << 2;                // bits 2-4
    b |= static_cast<Bits>(k.specular_approx) << 5;    // bits 5-6
    b |= Bits{k.energy_normalized} << 7;
    b |= Bits{k.attenuation} << 8;
    b |= Bits{k.ambient} << 9;
    b |= Bits{k.diffuse} << 10;
    b |= Bits{k.specular} << 11;
    b |= count(k.directional_lights) << 12;            // bits 12-16
    b |= count(k.point_lights) << 17;                  // bits 17-21
    b |= count(k.spot_lights) << 22;                   // bits 22-26
    b |= Bits{k.generic} << 27;
    b |= Bits{k.debug_outputs} << 28;
    b |= Bits{k.capture_vertices} << 29;
    b |= Bits{k.constant_color} << 30;
    b |= Bits{k.one_sided} << 31;
    b |= static_cast<Bits>(k.convention) << 32;        // bits 32-33
    b |= Bits{k.local_viewer} << 34;
    b |= Bits{k.light_ambient} << 35;
    b |= Bits{k.diffuse_map} << 36;
    b |= Bits{k.specular_map} << 37;
    b |= Bits{k.encode_srgb} << 38;
    return b;
}

std::string VariantKey::describe() const {
    const VariantKey k = normalized();
    std::ostringstream out;
    out << toString(k.shading);
    if (k.generic) {
        out << " generic";
    } else {
        if (k.specular) {
            out << "/" << toString(k.model);
            if (k.specular_approx != SpecularApprox::Pow) out << " " << toString(k.specular_approx);
            if (k.energy_normalized) out << " normalized";
        } else {
            out << " no-specular";
        }
        out << " D" << k.directional_lights << " P" << k.point_lights << " S" << k.spot_lights;
        if (k.attenuation) out << " att";
        if (!k.ambient) out << " no-ambient";
        if (!k.diffuse) out << " no-diffuse";
        if (k.convention != Convention::Lecture) out << " " << toString(k.convention);
        if (k.light_ambient) out << " light-ambient";
        if (!k.local_viewer) out << " infinite-viewer";
    }
    if (k.diffuse_map) out << " diffuse-map";
    if (k.specular_map) out << " specular-map";
    if (k.encode_srgb) out << " srgb-display";
    if (k.constant_color) out << " constant-colour";
    if (k.debug_outputs) out << " debug";
    if (k.capture_vertices) out << " capture";
    return out.str();
}

std::string variantDefines(const VariantKey& key) {
    const VariantKey k = key.normalized();
    std::ostringstream out;
    auto define = [&out](const char* name, long value) { out << "#define " << name << " " << value << "\n"; };
    define("SHADING_FLAT", k.shading == ShadingModel::Flat);
    define("SHADING_GOURAUD", k.shading == ShadingModel::Gouraud);
    define("SHADING_PHONG", k.shading == ShadingModel::Phong);
    define("LIGHTING_MODEL", static_cast<long>(k.model));
    define("SPECULAR_APPROX", static_cast<long>(k.specular_approx));  // lighting.glsl's SPECULAR_APPROX_*
    define("ENERGY_NORMALIZED", k.energy_normalized);
    define("HAS_ATTENUATION", k.attenuation);
    define("HAS_AMBIENT", k.ambient);
    define("HAS_DIFFUSE", k.diffuse);
    define("HAS_SPECULAR", k.specular);
    define("NUM_DIR_LIGHTS", k.directional_lights);
    define("NUM_POINT_LIGHTS", k.point_lights);
    define("NUM_SPOT_LIGHTS", k.spot_lights);
    define("GENERIC", k.generic);
    define("DEBUG_OUTPUTS", k.debug_outputs);
    define("CAPTURE_VERTICES", k.capture_vertices);
    define("CONSTANT_COLOR", k.constant_color);
    define("ONE_SIDED", k.one_sided);
    define("ENCODE_SRGB", k.encode_srgb);
    // Exactly one CONVENTION_* is 1 (lighting.glsl's LIGHTING_* switches read them).
    define("CONVENTION_LECTURE", k.convention == Convention::Lecture);
    define("CONVENTION_OPENGL", k.convention == Convention::OpenGL);
    define("CONVENTION_LEARNOPENGL", k.convention == Convention::LearnOpenGL);
    define("LOCAL_VIEWER", k.local_viewer);
    define("HAS_LIGHT_AMBIENT", k.light_ambient);
    define("HAS_DIFFUSE_MAP", k.diffuse_map);
    define("HAS_SPECULAR_MAP", k.specular_map);
    return out.str();
}

std::vector<VariantKey> neighbourKeys(const VariantKey& key, bool back_faces_culled) {
    VariantKey base = key;
    base.one_sided = back_faces_culled;
    base = base.normalized();
    std::vector<VariantKey> keys;
    std::set<std::uint64_t> seen{base.bits()};
    auto add = [&](const VariantKey& k) {
        if (seen.insert(k.bits()).second) keys.push_back(k.normalized());
    };
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        VariantKey k = key;
        k.shading = shading;
        k.one_sided = back_faces_culled;
        if (shading != base.shading) add(k);
    }
    if (base.generic) return keys;

    VariantKey other_model = base;
    other_model.model = nextModel(base.model);
    // A key without specular does not depend on the model: the neighbour is then the same program.
    add(other_model);
    const int total = base.directional_lights + base.point_lights + base.spot_lights;
    for (int VariantKey::*count : {&VariantKey::point_lights, &VariantKey::directional_lights, &VariantKey::spot_lights}) {
        if (total < gl_interface::kMaxLights) {
            VariantKey more = base;
            ++(more.*count);
            add(more);
        }
        if (base.*count > 0) {
            VariantKey fewer = base;
            --(fewer.*count);
            add(fewer);
        }
    }
    for (bool VariantKey::*term : {&VariantKey::specular, &VariantKey::ambient, &VariantKey::diffuse}) {
        VariantKey toggled = base;
        toggled.*term = !(base.*term);
        add(toggled);
    }
    if (base.point_lights + base.spot_lights > 0) {
        VariantKey toggled = base;
        toggled.attenuation = !base.attenuation;
        add(toggled);
    }
    for (SpecularApprox approx : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian}) {
        VariantKey k = base;
        k.specular_approx = approx;
        add(k);
    }
    VariantKey normalisation = base;
    normalisation.energy_normalized = !base.energy_normalized;
    add(normalisation);
    VariantKey generic = base;
    generic.generic = true;
    add(generic);
    return keys;
}

std::string lightingModelChunk(const VariantKey& key) {
    const VariantKey k = key.normalized();
    if (!k.generic) return std::string("#include \"") + info(k.model).glsl_file + "\"\n";
    std::string files, choice;
    for (const LightingModelInfo& m : lightingModels()) {
        const std::string id = std::to_string(static_cast<int>(m.id));
        files += "#define modelSpecular modelSpecular" + id + "\n#include \"" + m.glsl_file + "\"\n#undef modelSpecular\n";
        choice += "    if (u_modes.x == " + id + ") return modelSpecular" + id + "(n_dot_l, n, l, v, k_s);\n";
    }
    // u_modes.x is uploaded from the scene's model (uniform_blocks.cpp), so the final return is
    // never reached; GLSL needs it all the same.
    return files + "vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {\n" + choice +
           "    return vec3(0.0);\n}\n";
}

ShaderLibrary ShaderLibrary::embedded() {
    ShaderLibrary library;
    library.origin_ = "embedded";
    for (const EmbeddedShaderFile& file : embeddedShaderFiles())
        library.files_.emplace(std::string(file.name), std::string(file.text));
    return library;
}

ShaderLibrary ShaderLibrary::fromDirectory(const std::filesystem::path& directory) {
    ShaderLibrary library;
    library.origin_ = directory.string();
    for (const EmbeddedShaderFile& file : embeddedShaderFiles()) {
        const std::filesystem::path path = directory / std::string(file.name);
        std::ifstream in(path, std::ios::binary);
        if (!in) throw std::runtime_error("shader file " + path.string() + ": cannot be opened");
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad()) throw std::runtime_error("shader file " + path.string() + ": read error");
        library.files_.emplace(std::string(file.name), text.str());
    }
    return library;
}

const std::string& ShaderLibrary::text(std::string_view name) const {
    const auto it = files_.find(name);
    if (it == files_.end())
        throw std::runtime_error("shader library (" + origin_ + ") has no file '" + std::string(name) + "'");
    return it->second;
}

namespace {

// The file name of an `#include "name"` line, or empty if the line is something else.
std::string includedName(const std::string& line) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line.compare(i, 8, "#include") != 0) return {};
    const std::size_t open = line.find('"', i + 8);
    const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close == std::string::npos) return {};
    return line.substr(open + 1, close - open - 1);
}

class StageAssembler {
public:
    StageAssembler(const ShaderLibrary& library, std::string_view lighting_model)
        : library_(library), lighting_model_(lighting_model) {}

    void append(std::string_view file_name, std::string& out, std::vector<std::string>& file_names) {
        const int number = static_cast<int>(file_names.size());
        file_names.emplace_back(file_name);
        included_.emplace(file_name);
        // GLSL 4.10 §3.4: after "#line L S" the next line is line L of source string S.
        out += "#line 1 " + std::to_string(number) + "\n";
        std::istringstream lines(std::string(textOf(file_name)));
        std::string line;
        int line_number = 0;
        while (std::getline(lines, line)) {
            ++line_number;
            const std::string include = includedName(line);
            if (include.empty()) {
                out += line;
                out += '\n';
                continue;
            }
            if (!included_.contains(include)) append(include, out, file_names);
            out += "#line " + std::to_string(line_number + 1) + " " + std::to_string(number) + "\n";
        }
    }

private:
    std::string_view textOf(std::string_view file_name) const {
        if (file_name != kLightingModelInclude) return library_.text(file_name);
        if (lighting_model_.empty())
            throw std::runtime_error("shader assembly: " + std::string(kLightingModelInclude) +
                                     " is included, but no lighting model was given");
        return lighting_model_;
    }

    const ShaderLibrary& library_;
    std::string_view lighting_model_;
    std::set<std::string, std::less<>> included_;
};

}  // namespace

ShaderSource assembleStage(const ShaderLibrary& library, std::string_view main_file, const std::string& defines,
                           const std::string& label, std::string_view lighting_model) {
    ShaderSource source;
    source.label = label;
    source.file_names.push_back("<variant defines>");
    // The profile's version line must come first; the defines follow it, still in source string 0.
    source.text = gl_profile::kShaderPrelude + defines;
    StageAssembler(library, lighting_model).append(main_file, source.text, source.file_names);
    return source;
}

}  // namespace shadelab::gl
