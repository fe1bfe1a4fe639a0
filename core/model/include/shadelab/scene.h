// scene.h — the plain description of everything shadelab draws.
//
// Contract: a Scene is a value type with no GL and no UI state. The explorer edits one, the preset
// loader fills one, the renderer and the CPU reference read one. All quantities are in double so that
// a preset round-trips exactly (save(load(x)) == x); the GPU path converts to float at upload.
//
// Units and conventions (see docs/presets.md for the JSON names):
//   * Positions are world space, in scene units. Directions need not be normalised (the consumers do).
//   * A directional or spot light's `direction` is the way the light TRAVELS: from the light into the
//     scene. The lighting vector l used in the formulas is therefore -direction for directional lights.
//   * Colours are linear RGB; they are not clamped to [0,1] (an intensity may exceed 1).
//   * Angles in the Scene are in degrees; the reference and shaders work in radians/cosines.
#pragma once

#include "shadelab/texture_map.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

using Vec3 = glm::dvec3;

// How a colour is assigned to pixels (the lecture's "shading models").
enum class ShadingModel {
    Flat,     // one normal and one colour per polygon (lit once, at the polygon's centroid)
    Gouraud,  // lit per vertex, colours interpolated
    Phong,    // normals interpolated, lit per pixel
};

// Which specular lobe is used (the lecture's "lighting models").
enum class LightingModel {
    Phong,       // k_s (r·v)^alpha,  r = 2(l·n)n - l
    BlinnPhong,  // k_s (n·h)^beta,   h = (l+v)/|l+v|
    CookTorrance,  // F D V (n·l): Beckmann D, Cook and Torrance's G (lighting_models.h)
    Ggx,           // F D V (n·l): GGX D, height-correlated Smith V (lighting_models.h)
};

// How x^s is evaluated for the specular lobe. Pow is exact; the others trade error for speed. The
// reference evaluates each of them in double, so the GPU can be compared per choice.
enum class SpecularApprox {
    Pow,                // x^s
    Schlick,            // x / (s - s*x + x)            (Schlick 1994, Graphics Gems IV)
    SphericalGaussian,  // exp2(s * log2(e) * (x - 1))  (spherical-Gaussian fit of x^s)
};

enum class LightType { Directional, Point, Spot };

// Which code base's reading of "the Phong model" is evaluated (docs/conventions.md). Real code
// bases disagree in the details; the reference, the shaders and the explorer all follow this choice.
enum class Convention {
    Lecture,      // shadelab's default: spec gated by n.l > 0 and n.v > 0; classic spot (exponent, hard
                  // cutoff, optional soft edge); no per-light ambient
    OpenGL,       // classic fixed function (GL 2.1 section 2.14.1): per-light ambient k_a * Light::ambient,
                  // attenuated and spotted; spec gated by n.l > 0 only; spot (cos)^exponent inside the
                  // cutoff (soft_edge_deg ignored); Options::local_viewer chooses v
    LearnOpenGL,  // LearnOpenGL's lighting chapters: no gate on spec at all (highlights may appear on the
                  // unlit side); spot = clamp((cos - cos_outer)/(cos_inner - cos_outer), 0, 1) with
                  // outer = cutoff_deg, inner = cutoff_deg - soft_edge_deg, no exponent
};

struct Material {
    Vec3 ambient{0.2, 0.2, 0.2};   // k_a
    Vec3 diffuse{0.8, 0.8, 0.8};   // k_d
    Vec3 specular{0.5, 0.5, 0.5};  // k_s
    double shininess = 32.0;       // alpha (Phong) or beta (Blinn-Phong); must be >= 0
    // r of the microfacet models (Cook-Torrance, GGX), in [kMinRoughness, 1]; their alpha is r^2.
    // The Phong models ignore it.
    double roughness = 0.5;
    // Texture maps (docs/textures.md), sampled at the mesh's uv; the mesh must have uvs. A colour map D
    // (sRGB file, decoded to linear) gives k_a' = D * k_a and k_d' = D * k_d; a data map S (linear file)
    // gives k_s' = S * k_s, channel by channel. Paths are as written; ResolvedObjs::texture resolves them.
    std::optional<TextureMap> diffuse_map;
    std::optional<TextureMap> specular_map;
    bool operator==(const Material&) const = default;
};

// A(d) = constant + linear*d + quadratic*d^2; the light's contribution is divided by A(d).
// Valid when all three are >= 0 and A(d) > 0 for every d >= 0 (i.e. constant > 0, or constant == 0
// with the check done by validateAttenuation in preset.h).
struct Attenuation {
    double constant = 1.0;
    double linear = 0.0;
    double quadratic = 0.0;
    bool operator==(const Attenuation&) const = default;
    bool isConstantOne() const { return constant == 1.0 && linear == 0.0 && quadratic == 0.0; }
};

struct Light {
    LightType type = LightType::Point;
    bool enabled = true;
    Vec3 position{2.0, 2.0, 2.0};     // point and spot
    Vec3 direction{-1.0, -1.0, -1.0}; // directional and spot: the way the light travels
    Vec3 color{1.0, 1.0, 1.0};        // I_p, linear RGB intensity
    Attenuation attenuation{};        // point and spot only; directional lights never attenuate
    // Spot only. Classic OpenGL: factor = (cos angle)^exponent inside the cone of half-angle
    // cutoff_deg, 0 outside. soft_edge_deg > 0 adds a smooth ramp from 0 at the cutoff to 1 at
    // (cutoff_deg - soft_edge_deg), multiplied onto the classic factor.
    double cutoff_deg = 25.0;    // (0, 90]
    double exponent = 0.0;       // >= 0
    double soft_edge_deg = 0.0;  // [0, cutoff_deg]
    // Per-light ambient intensity a_cli (linear RGB, >= 0), used only by Convention::OpenGL, where the
    // light adds k_a * ambient / A(d) * spot. The other conventions ignore it.
    Vec3 ambient{0.0, 0.0, 0.0};
    bool operator==(const Light&) const = default;
};

// Which terms contribute (the explorer's term toggles; all on by default).
struct Terms {
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;
    bool operator==(const Terms&) const = default;
};

enum class MeshShape { Sphere, Icosphere, Cube, Torus, Plane, Obj };

struct MeshDesc {
    MeshShape shape = MeshShape::Sphere;
    // Sphere: stacks = detail, slices = 2*detail. Icosphere: subdivision level (0..7).
    // Torus: rings = detail, sides = max(3, detail/2). Cube and plane: subdivisions per edge.
    // Valid ranges: detailRange() in mesh.h.
    int detail = 32;
    std::string obj_path;  // MeshShape::Obj only; as written in the preset (relative or absolute)
    // true: the built mesh is moved and scaled uniformly so that its bounding sphere (boundingSphere in
    // mesh.h) has centre 0 and radius 1, before the object's transform (fitToUnitSphere in mesh_fit.h).
    // Meant for OBJ files of any size; a built-in shape already lies in the unit sphere.
    bool fit = false;
    bool operator==(const MeshDesc&) const = default;
};

// Model matrix = T * Rz * Ry * Rx * S (rotations applied x first, angles in degrees).
struct Transform {
    Vec3 translate{0.0, 0.0, 0.0};
    Vec3 rotate_deg{0.0, 0.0, 0.0};
    Vec3 scale{1.0, 1.0, 1.0};
    bool operator==(const Transform&) const = default;
};

// One thing in the scene: its own mesh, material and transform. The lights, the camera, the ambient
// light, the background, the shading and lighting models and the convention are the scene's and apply
// to every object alike. Texture maps, when they come, belong to the Material.
struct Object {
    std::string name;  // shown in the explorer; may be empty; need not be unique
    MeshDesc mesh{};
    Material material{};
    Transform transform{};
    bool operator==(const Object&) const = default;
};

// The most objects a Scene may hold: the preset loader refuses more and the renderer throws for more.
// Each object is one draw (and a few uniform uploads), so the bound keeps a frame's cost bounded.
inline constexpr std::size_t kMaxObjects = 256;

// The schema version of the preset a scene was read from (0: built in code). It is bookkeeping, not
// part of the scene's value: two scenes compare equal whatever it holds. The writer keeps a scene
// read from version 1 as version 1 while it still fits that schema (preset.h).
struct PresetOrigin {
    int version = 0;
    bool operator==(const PresetOrigin&) const { return true; }
};

struct Camera {
    Vec3 eye{0.0, 0.0, 4.0};
    Vec3 target{0.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fov_deg = 45.0;  // vertical field of view; aspect = image width / height
    double near = 0.1;
    double far = 100.0;
    // The view's shape the scene was composed for (width / height, > 0). A view narrower than that keeps
    // its horizontal extent instead of fov_deg (viewFovDeg, camera.h); unset: fov_deg at any shape.
    std::optional<double> aspect;
    bool operator==(const Camera&) const = default;
};

// Rendering options that are not physical parameters.
struct Options {
    bool energy_normalized = false;  // multiply lobes by (alpha+2)/2pi (Phong) or (beta+8)/8pi (Blinn)
    SpecularApprox specular_approx = SpecularApprox::Pow;
    Terms terms{};
    Convention convention = Convention::Lecture;  // see the enum and docs/conventions.md
    // Convention::OpenGL only (GL_LIGHT_MODEL_LOCAL_VIEWER). true: v = normalize(eye - point). false: v
    // is the constant direction toward the viewer, (0,0,1) in eye space, i.e. in world space
    // normalize(camera.eye - camera.target), for the half vector and for r.v alike. The other
    // conventions always use the local viewer.
    bool local_viewer = true;
    bool operator==(const Options&) const = default;
};

struct Scene {
    std::string name = "Default scene";
    ShadingModel shading = ShadingModel::Phong;
    LightingModel model = LightingModel::BlinnPhong;
    Vec3 ambient_light{0.2, 0.2, 0.2};  // I_a
    std::vector<Light> lights;
    // Drawn in this order (the renderer may reorder draws, never the result: depth decides). Index i
    // is the object id of DebugImages::polygon. At most kMaxObjects. The default holds one object.
    std::vector<Object> objects{Object{}};
    Camera camera{};
    Vec3 background{0.05, 0.05, 0.08};
    Options options{};
    bool srgb_output = false;  // images are written linear unless a preset asks for sRGB
    PresetOrigin origin{};
    bool operator==(const Scene&) const = default;
};

// The built-in scene shown when no preset is given: a gold-ish Blinn-Phong sphere, one point light
// and one directional fill light.
Scene defaultScene();

// Names used in presets, the CLI and the UI ("flat", "gouraud", "phong", "blinn-phong", ...). The
// lighting models' names are their keys in lighting_models.h.
const char* toString(ShadingModel);
const char* toString(LightingModel);
const char* toString(SpecularApprox);
const char* toString(LightType);
const char* toString(MeshShape);
const char* toString(Convention);  // "lecture", "opengl", "learnopengl"
// Parsers return false (and leave `out` untouched) for an unknown name.
bool parse(const std::string& name, ShadingModel& out);
bool parse(const std::string& name, LightingModel& out);
bool parse(const std::string& name, SpecularApprox& out);
bool parse(const std::string& name, LightType& out);
bool parse(const std::string& name, MeshShape& out);
bool parse(const std::string& name, Convention& out);

}  // namespace shadelab
