// Shader variants: the interface constants, the key space (every variant compiles and links), the
// std140 mirrors, the program cache and hot reload, uniform/mesh upload caching, light culling.
#include "shadelab/gl_objects.h"
#include "light_culling.h"
#include "program_cache.h"
#include "shader_variant.h"
#include "uniform_blocks.h"
#include "shadelab/embedded_shaders.h"
#include "shadelab/gl_interface.h"
#include "shadelab/mesh.h"
#include "gl_test.h"
#include "image_compare.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace shadelab::gl {
namespace {

// ---------------------------------------------------------------------------------------------
// Without a context

TEST(GlInterface, InterfaceGlslAndGlInterfaceHAgreeOnEveryConstant) {
    const std::string_view text = embeddedShader("interface.glsl");
    ASSERT_FALSE(text.empty()) << "interface.glsl is not embedded";
    std::map<std::string, long> glsl;
    std::istringstream lines{std::string(text)};
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream words(line);
        std::string directive, name, value, rest;
        words >> directive;
        if (directive != "#define") continue;
        words >> name >> value;
        ASSERT_FALSE(words >> rest) << "interface.glsl must hold plain '#define NAME INTEGER' lines: " << line;
        std::size_t used = 0;
        const long parsed = std::stol(value, &used);
        ASSERT_EQ(used, value.size()) << "not an integer: " << line;
        ASSERT_TRUE(glsl.emplace(name, parsed).second) << "defined twice: " << name;
    }
    EXPECT_EQ(glsl.size(), gl_interface::kInterfaceConstants.size());
    for (const auto& constant : gl_interface::kInterfaceConstants) {
        const auto it = glsl.find(std::string(constant.name));
        ASSERT_NE(it, glsl.end()) << constant.name << " is in gl_interface.h but not in interface.glsl";
        EXPECT_EQ(it->second, constant.value) << constant.name;
    }
    for (const auto& entry : glsl) {
        // A plain reference, not a structured binding: clang 14 cannot capture those in a lambda.
        const std::string& name = entry.first;
        const bool mirrored = std::any_of(gl_interface::kInterfaceConstants.begin(),
                                          gl_interface::kInterfaceConstants.end(),
                                          [&](const auto& c) { return c.name == name; });
        EXPECT_TRUE(mirrored) << name << " is in interface.glsl but not in gl_interface.h";
    }
    // The named constants are the table's values (a typo in one place would otherwise hide).
    EXPECT_EQ(glsl.at("MAX_LIGHTS"), gl_interface::kMaxLights);
    EXPECT_EQ(glsl.at("ATTR_POLYGON_ID"), static_cast<long>(gl_interface::kAttribPolygonId));
    EXPECT_EQ(glsl.at("LIGHTS_BLOCK_BINDING"), static_cast<long>(gl_interface::kLightsBlockBinding));
}

// The key space the compile test walks: every shading model x lighting model x debug outputs, each
// with light counts from none to the maximum (including all lights of one kind), and every specular
// approximation x energy normalisation with a few counts.
std::vector<VariantKey> enumerateKeys() {
    std::vector<VariantKey> keys;
    const int all_counts[][3] = {{0, 0, 0}, {1, 1, 1}, {16, 0, 0}, {0, 16, 0}, {0, 0, 16}, {2, 3, 4}, {5, 5, 6}};
    const int few_counts[][3] = {{1, 1, 1}, {5, 5, 6}};
    auto add = [&keys](ShadingModel shading, LightingModel model, SpecularApprox approx, bool energy, bool debug,
                       const int* c) {
        keys.push_back(VariantKey{.shading = shading,
                                  .model = model,
                                  .specular_approx = approx,
                                  .energy_normalized = energy,
                                  .attenuation = c[1] + c[2] > 0,
                                  .directional_lights = c[0],
                                  .point_lights = c[1],
                                  .spot_lights = c[2],
                                  .debug_outputs = debug});
    };
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
            for (bool debug : {false, true}) {
                for (const auto& c : all_counts) add(shading, model, SpecularApprox::Pow, false, debug, c);
                for (SpecularApprox approx :
                     {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian})
                    for (bool energy : {false, true}) {
                        if (approx == SpecularApprox::Pow && !energy) continue;  // done above
                        for (const auto& c : few_counts) add(shading, model, approx, energy, debug, c);
                    }
            }
    // Terms switched off, attenuation off with point lights, and the capture programs.
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        for (int mask = 0; mask < 8; ++mask) {
            VariantKey key{.shading = shading, .ambient = (mask & 1) != 0, .diffuse = (mask & 2) != 0,
                           .specular = (mask & 4) != 0, .directional_lights = 1, .point_lights = 2, .spot_lights = 1};
            keys.push_back(key);
        }
        keys.push_back(VariantKey{.shading = shading, .attenuation = false, .point_lights = 3});
        for (bool debug : {false, true})
            for (bool capture : {false, true})
                keys.push_back(VariantKey{.shading = shading, .generic = true, .debug_outputs = debug,
                                          .capture_vertices = capture});
        if (shading != ShadingModel::Phong)
            keys.push_back(VariantKey{.shading = shading, .attenuation = true, .directional_lights = 1,
                                      .point_lights = 1, .spot_lights = 1, .capture_vertices = true});
    }
    // The conventions switch: each convention (OpenGL with and without the local viewer and the
    // per-light ambient) x shading x lighting model, with and without debug outputs, a few light
    // counts, and the capture programs.
    struct ConventionVariant {
        Convention convention;
        bool local_viewer;
        bool light_ambient;
    };
    const ConventionVariant conventions[] = {{Convention::OpenGL, true, false},
                                             {Convention::OpenGL, true, true},
                                             {Convention::OpenGL, false, true},
                                             {Convention::LearnOpenGL, true, false}};
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
            for (const ConventionVariant& c : conventions)
                for (const auto& counts : few_counts)
                    for (bool debug : {false, true}) {
                        VariantKey key{.shading = shading, .model = model, .attenuation = true,
                                       .directional_lights = counts[0], .point_lights = counts[1],
                                       .spot_lights = counts[2], .debug_outputs = debug};
                        key.convention = c.convention;
                        key.local_viewer = c.local_viewer;
                        key.light_ambient = c.light_ambient;
                        keys.push_back(key);
                        if (shading != ShadingModel::Phong && !debug) {
                            key.capture_vertices = true;
                            keys.push_back(key);
                        }
                    }
    return keys;
}

TEST(GlVariantKey, DistinctProgramsHaveDistinctBits) {
    std::map<std::uint64_t, std::string> seen;  // bits -> the defines they stand for
    for (const VariantKey& key : enumerateKeys()) {
        const std::string defines = variantDefines(key);
        const auto [it, inserted] = seen.emplace(key.bits(), defines);
        // Equal bits must mean an identical program (the cache would otherwise hand out the wrong one).
        if (!inserted) {
            EXPECT_EQ(it->second, defines) << key.describe();
        }
    }
    std::set<std::string> programs;
    for (const auto& [bits, defines] : seen) programs.insert(defines);
    EXPECT_EQ(programs.size(), seen.size()) << "two different keys produce the same program";
}

TEST(GlVariantKey, GenericKeysKeepOnlyTheStructure) {
    VariantKey a{.shading = ShadingModel::Gouraud, .model = LightingModel::Phong, .point_lights = 3, .generic = true};
    VariantKey b{.shading = ShadingModel::Gouraud, .model = LightingModel::BlinnPhong,
                 .specular_approx = SpecularApprox::Schlick, .directional_lights = 7, .generic = true};
    EXPECT_EQ(a.bits(), b.bits());
    EXPECT_EQ(a.describe(), "gouraud generic");
    b.debug_outputs = true;
    EXPECT_NE(a.bits(), b.bits());
    EXPECT_NE(variantDefines(a).find("#define GENERIC 1"), std::string::npos);
}

TEST(GlVariantKey, DescribeAndDefinesFollowTheKey) {
    const VariantKey key{.shading = ShadingModel::Phong, .model = LightingModel::BlinnPhong,
                         .specular_approx = SpecularApprox::SphericalGaussian, .attenuation = true,
                         .directional_lights = 1, .point_lights = 2, .spot_lights = 0, .debug_outputs = true};
    EXPECT_EQ(key.describe(), "phong/blinn-phong spherical-gaussian D1 P2 S0 att debug");
    const std::string defines = variantDefines(key);
    for (const char* line : {"#define SHADING_PHONG 1\n", "#define SHADING_FLAT 0\n", "#define LIGHTING_MODEL 1\n",
                             "#define SPECULAR_APPROX 2\n", "#define NUM_POINT_LIGHTS 2\n",
                             "#define HAS_ATTENUATION 1\n", "#define DEBUG_OUTPUTS 1\n"})
        EXPECT_NE(defines.find(line), std::string::npos) << line;
    // Without specular the model does not matter: one program for both.
    VariantKey no_spec_phong{.model = LightingModel::Phong, .specular = false, .point_lights = 1};
    VariantKey no_spec_blinn{.model = LightingModel::BlinnPhong, .specular = false, .point_lights = 1};
    EXPECT_EQ(no_spec_phong.bits(), no_spec_blinn.bits());
    EXPECT_THROW((VariantKey{.point_lights = gl_interface::kMaxLights + 1}.bits()), std::invalid_argument);
}

VariantKey withConvention(VariantKey key, Convention convention, bool local_viewer = true, bool light_ambient = false) {
    key.convention = convention;
    key.local_viewer = local_viewer;
    key.light_ambient = light_ambient;
    return key;
}

TEST(GlVariantKey, TheConventionIsKeptOnlyWhereItChangesTheProgram) {
    const VariantKey lit{.model = LightingModel::BlinnPhong, .attenuation = true, .point_lights = 1, .spot_lights = 1};
    const VariantKey lecture = withConvention(lit, Convention::Lecture);
    const VariantKey opengl = withConvention(lit, Convention::OpenGL);
    const VariantKey opengl_all = withConvention(lit, Convention::OpenGL, false, true);
    const VariantKey learnopengl = withConvention(lit, Convention::LearnOpenGL);
    std::set<std::uint64_t> distinct{lecture.bits(), opengl.bits(), opengl_all.bits(), learnopengl.bits()};
    EXPECT_EQ(distinct.size(), 4u);
    EXPECT_EQ(lecture.describe(), "phong/blinn-phong D0 P1 S1 att");
    EXPECT_EQ(opengl.describe(), "phong/blinn-phong D0 P1 S1 att opengl");
    EXPECT_EQ(opengl_all.describe(), "phong/blinn-phong D0 P1 S1 att opengl light-ambient infinite-viewer");
    EXPECT_EQ(learnopengl.describe(), "phong/blinn-phong D0 P1 S1 att learnopengl");

    // Every CONVENTION_* switch is defined, exactly one of them 1.
    const std::string defines = variantDefines(opengl_all);
    for (const char* line : {"#define CONVENTION_LECTURE 0\n", "#define CONVENTION_OPENGL 1\n",
                             "#define CONVENTION_LEARNOPENGL 0\n", "#define LOCAL_VIEWER 0\n",
                             "#define HAS_LIGHT_AMBIENT 1\n"})
        EXPECT_NE(defines.find(line), std::string::npos) << line;
    const std::string lecture_defines = variantDefines(lecture);
    for (const char* line : {"#define CONVENTION_LECTURE 1\n", "#define CONVENTION_OPENGL 0\n",
                             "#define LOCAL_VIEWER 1\n", "#define HAS_LIGHT_AMBIENT 0\n"})
        EXPECT_NE(lecture_defines.find(line), std::string::npos) << line;
    EXPECT_NE(variantDefines(learnopengl).find("#define CONVENTION_LEARNOPENGL 1\n"), std::string::npos);

    // A diffuse-only point light is lit alike by all three: one program.
    const VariantKey diffuse_only{.specular = false, .point_lights = 2};
    EXPECT_EQ(withConvention(diffuse_only, Convention::OpenGL).bits(), diffuse_only.bits());
    EXPECT_EQ(withConvention(diffuse_only, Convention::LearnOpenGL).bits(), diffuse_only.bits());
    EXPECT_EQ(withConvention(diffuse_only, Convention::OpenGL).describe(), "phong no-specular D0 P2 S0");
    // ... unless it has a per-light ambient (OpenGL only) or a spot light (the cones differ).
    EXPECT_NE(withConvention(diffuse_only, Convention::OpenGL, true, true).bits(), diffuse_only.bits());
    EXPECT_EQ(withConvention(diffuse_only, Convention::LearnOpenGL, true, true).bits(),
              diffuse_only.bits()) << "light_ambient is OpenGL's alone";
    const VariantKey diffuse_spot{.specular = false, .spot_lights = 1};
    EXPECT_NE(withConvention(diffuse_spot, Convention::LearnOpenGL).bits(), diffuse_spot.bits());
    // The viewer only matters to the specular lobe, and only under OpenGL.
    EXPECT_EQ(withConvention(diffuse_spot, Convention::OpenGL, false).bits(),
              withConvention(diffuse_spot, Convention::OpenGL, true).bits());
    EXPECT_EQ(withConvention(lit, Convention::LearnOpenGL, false).bits(), learnopengl.bits());
    // No lights at all: only I_a k_a, the same everywhere.
    EXPECT_EQ(withConvention(VariantKey{}, Convention::LearnOpenGL).bits(), VariantKey{}.bits());
    // The generic program reads the convention from Frame.u_convention.
    const VariantKey generic{.point_lights = 1, .generic = true};
    EXPECT_EQ(withConvention(generic, Convention::OpenGL, false, true).bits(), generic.bits());
    EXPECT_EQ(withConvention(generic, Convention::OpenGL, false, true).describe(), "phong generic");
}

// ---------------------------------------------------------------------------------------------
// Light culling bounds (CPU only)

Scene cullingScene() {
    Scene scene = defaultScene();
    scene.lights.clear();
    scene.objects[0].material.diffuse = {0.8, 0.8, 0.8};
    scene.objects[0].material.specular = {0.5, 0.5, 0.5};
    return scene;
}

TEST(GlLightCulling, FarAttenuatedPointLightIsCulledNearOneIsKept) {
    Scene scene = cullingScene();
    Light far;
    far.type = LightType::Point;
    far.position = {0.0, 0.0, 100.0};
    far.attenuation = {1.0, 0.0, 1.0};  // A(99) = 9802: 1.3 / 9802 < 1/510
    Light near = far;
    near.position = {0.0, 0.0, 3.0};
    scene.lights = {far, near};
    const BoundingSphere sphere{{0.0, 0.0, 0.0}, 1.0};
    const double bound_far = maxContribution(scene, far, sphere);
    EXPECT_NEAR(bound_far, 1.3 / attenuationAt(far.attenuation, 99.0), 1e-12);
    const LightCulling culling = selectLights(scene, sphere, true);
    EXPECT_EQ(culling.culled, 1);
    ASSERT_EQ(culling.selection.point.size(), 1u);
    EXPECT_EQ(culling.selection.point[0], 1u);
    // Without culling both stay.
    EXPECT_EQ(selectLights(scene, sphere, false).selection.point.size(), 2u);
}

TEST(GlLightCulling, SpotConeTestAgainstTheSphere) {
    Scene scene = cullingScene();
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0, 5.0, 0.0};
    spot.cutoff_deg = 20.0;
    spot.direction = {0.0, -1.0, 0.0};  // straight at the sphere
    const BoundingSphere sphere{{0.0, 0.0, 0.0}, 1.0};
    EXPECT_GT(maxContribution(scene, spot, sphere), 1.0);
    spot.direction = {0.0, 1.0, 0.0};  // away from it
    EXPECT_EQ(maxContribution(scene, spot, sphere), 0.0);
    // Aimed just past the sphere's edge: angle to centre 30 deg, angular radius asin(1/5) = 11.5 deg,
    // so the nearest direction is 18.5 deg off axis, inside a 20 deg cone.
    const double aim = 30.0 * std::acos(-1.0) / 180.0;
    spot.direction = {std::sin(aim), -std::cos(aim), 0.0};
    EXPECT_GT(maxContribution(scene, spot, sphere), 0.0);
    spot.cutoff_deg = 15.0;  // now the whole sphere is outside
    EXPECT_EQ(maxContribution(scene, spot, sphere), 0.0);
}

TEST(GlLightCulling, BoundCoversEveryPointOfTheSphere) {
    // Sample points on the sphere with every normal the reference can see: no contribution may exceed
    // the bound.
    Scene scene = cullingScene();
    scene.objects[0].material.shininess = 8.0;
    scene.options.energy_normalized = true;
    scene.ambient_light = {0.0, 0.0, 0.0};  // only the light's own contribution is bounded
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.5, 2.5, 0.3};
    spot.direction = {-0.2, -1.0, 0.1};
    spot.cutoff_deg = 35.0;
    spot.exponent = 4.0;
    spot.attenuation = {0.5, 0.2, 0.1};
    scene.lights = {spot};
    const BoundingSphere sphere{{0.2, 0.1, -0.1}, 0.8};
    const double bound = maxContribution(scene, spot, sphere);
    double largest = 0.0;
    for (int i = 0; i < 4000; ++i) {
        const double u = (i % 63) / 62.0, w = (i / 63) / 63.0;
        const double theta = std::acos(1.0 - 2.0 * u), phi = 2.0 * std::acos(-1.0) * w;
        const Vec3 dir{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
        const Vec3 p = sphere.center + dir * sphere.radius;
        for (const Vec3& n : {dir, glm::normalize(spot.position - p)}) {
            const Vec3 c = shadeColor(scene, p, n, spot.position);  // eye at the light: peak highlight
            largest = std::max({largest, c.x, c.y, c.z});
        }
    }
    EXPECT_GT(largest, 0.0);
    EXPECT_LE(largest, bound + 1e-12) << "largest sampled " << largest << ", bound " << bound;
}

TEST(GlLightCulling, TooManyLightsIsAClearError) {
    Scene scene = cullingScene();
    Light light;
    light.type = LightType::Directional;
    scene.lights.assign(gl_interface::kMaxLights + 1, light);
    try {
        selectLights(scene, {{0.0, 0.0, 0.0}, 1.0}, true);
        FAIL() << "17 lights accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("scene.lights: 17 enabled lights"), std::string::npos) << e.what();
    }
    scene.lights.back().enabled = false;  // disabled lights do not count
    EXPECT_NO_THROW(selectLights(scene, {{0.0, 0.0, 0.0}, 1.0}, true));
}

// ---------------------------------------------------------------------------------------------
// With a headless context (gl_test_context.h)

class GlVariants : public GlTest {};

TEST_F(GlVariants, EveryVariantCompilesAndLinks) {
    const ShaderLibrary library = ShaderLibrary::embedded();
    std::set<std::uint64_t> built;
    const auto start = std::chrono::steady_clock::now();
    for (const VariantKey& key : enumerateKeys()) {
        if (!built.insert(key.bits()).second) continue;
        try {
            const Program program = buildSurfaceProgram(library, key);
            EXPECT_NE(program.id(), 0u);
        } catch (const std::exception& e) {
            ADD_FAILURE() << key.describe() << ": " << e.what();
        }
    }
    EXPECT_NO_THROW(buildMarkerProgram(library));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[ variants ] " << built.size() << " surface programs + marker compiled and linked in " << seconds
              << " s\n";
    RecordProperty("variants_compiled", static_cast<int>(built.size()));
}

TEST_F(GlVariants, Std140MirrorsMatchTheDriversLayout) {
    // The generic debug Phong program uses every member of every block.
    const Program program = buildSurfaceProgram(ShaderLibrary::embedded(),
                                                VariantKey{.shading = ShadingModel::Phong, .generic = true});
    auto blockSize = [&](const char* name) {
        const GLuint index = glGetUniformBlockIndex(program.id(), name);
        EXPECT_NE(index, GL_INVALID_INDEX) << name;
        GLint size = 0;
        glGetActiveUniformBlockiv(program.id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        return static_cast<std::size_t>(size);
    };
    EXPECT_EQ(blockSize("Frame"), sizeof(FrameBlock));
    EXPECT_EQ(blockSize("MaterialBlock"), sizeof(MaterialBlock));
    EXPECT_EQ(blockSize("Lights"), sizeof(LightsBlock));
    auto offsetOf = [&](const char* name) {
        GLuint index = GL_INVALID_INDEX;
        glGetUniformIndices(program.id(), 1, &name, &index);
        EXPECT_NE(index, GL_INVALID_INDEX) << name;
        GLint offset = -1;
        glGetActiveUniformsiv(program.id(), 1, &index, GL_UNIFORM_OFFSET, &offset);
        return static_cast<std::size_t>(offset);
    };
    EXPECT_EQ(offsetOf("u_relative_from_object"), offsetof(FrameBlock, relative_from_object));
    EXPECT_EQ(offsetOf("u_normal_from_object"), offsetof(FrameBlock, normal_from_object));
    EXPECT_EQ(offsetOf("u_light_counts"), offsetof(FrameBlock, light_counts));
    EXPECT_EQ(offsetOf("u_modes"), offsetof(FrameBlock, modes));
    EXPECT_EQ(offsetOf("u_lobe"), offsetof(MaterialBlock, lobe));
    EXPECT_EQ(offsetOf("u_directional[1].color"), sizeof(DirectionalLightStd140) + offsetof(DirectionalLightStd140, color));
    EXPECT_EQ(offsetOf("u_point[0].attenuation"), offsetof(LightsBlock, point) + offsetof(PointLightStd140, attenuation));
    EXPECT_EQ(offsetOf("u_spot[2].cone"),
              offsetof(LightsBlock, spot) + 2 * sizeof(SpotLightStd140) + offsetof(SpotLightStd140, cone));
    // The conventions switch's members.
    EXPECT_EQ(offsetOf("u_view_direction"), offsetof(FrameBlock, view_direction));
    EXPECT_EQ(offsetOf("u_convention"), offsetof(FrameBlock, convention));
    EXPECT_EQ(offsetOf("u_directional[3].ambient"),
              3 * sizeof(DirectionalLightStd140) + offsetof(DirectionalLightStd140, ambient));
    EXPECT_EQ(offsetOf("u_point[1].ambient"),
              offsetof(LightsBlock, point) + sizeof(PointLightStd140) + offsetof(PointLightStd140, ambient));
    EXPECT_EQ(offsetOf("u_spot[1].ramp"),
              offsetof(LightsBlock, spot) + sizeof(SpotLightStd140) + offsetof(SpotLightStd140, ramp));
    EXPECT_EQ(offsetOf("u_spot[15].ambient"),
              offsetof(LightsBlock, spot) + 15 * sizeof(SpotLightStd140) + offsetof(SpotLightStd140, ambient));
}

Scene smallScene() {
    Scene scene = defaultScene();
    scene.objects[0].mesh.detail = 12;
    return scene;
}

TEST_F(GlVariants, PackedBlocksCarryTheConvention) {
    Scene scene = smallScene();
    scene.camera.eye = {1.0, 2.0, 5.0};
    scene.camera.target = {1.0, 0.0, 1.0};
    Light spot;
    spot.type = LightType::Spot;
    spot.cutoff_deg = 30.0;
    spot.soft_edge_deg = 10.0;
    spot.ambient = {0.5, 0.25, 2.0};
    scene.lights.push_back(spot);
    scene.lights[0].ambient = {1.0, 1.0, 1.0};
    const LightSelection all{{1}, {0}, {2}};
    // The lecture ignores the per-light ambient and the viewer option.
    scene.options.local_viewer = false;
    const FrameBlock lecture_frame = packFrame(scene, 1.0, all);
    EXPECT_EQ(lecture_frame.convention, glm::ivec4(0, 0, 0, 0));
    EXPECT_EQ(lecture_frame.view_direction.w, 0.0f);
    EXPECT_EQ(packLights(scene, all).spot[0].ambient, glm::vec4(0.0f));
    // OpenGL: k_a * a_cli per light, the non-local viewer's direction normalised in double.
    scene.options.convention = Convention::OpenGL;
    const FrameBlock frame = packFrame(scene, 1.0, all);
    EXPECT_EQ(frame.convention, glm::ivec4(1, 1, 0, 0));
    const Vec3 toward = glm::normalize(scene.camera.eye - scene.camera.target);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.view_direction[c], toward[c], 1e-7) << c;
    EXPECT_EQ(frame.view_direction.w, 1.0f);
    const LightsBlock lights = packLights(scene, all);
    EXPECT_EQ(lights.point[0].ambient, glm::vec4(glm::vec3(scene.objects[0].material.ambient), 0.0f));
    EXPECT_EQ(lights.spot[0].ambient, glm::vec4(glm::vec3(spot.ambient * scene.objects[0].material.ambient), 0.0f));
    EXPECT_EQ(lights.directional[0].ambient, glm::vec4(0.0f));  // the fill light has none
    scene.options.terms.ambient = false;
    EXPECT_EQ(packLights(scene, all).point[0].ambient, glm::vec4(0.0f)) << "the ambient toggle switches it off";
    // LearnOpenGL: the ramp's width is taken in double, the decision against kMinSpotConeWidth too.
    scene.options.convention = Convention::LearnOpenGL;
    const SpotLightStd140 ramp_spot = packLights(scene, all).spot[0];
    constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
    const double width = std::cos(20.0 * kRadiansPerDegree) - std::cos(30.0 * kRadiansPerDegree);
    EXPECT_EQ(ramp_spot.ramp, glm::vec4(static_cast<float>(std::cos(30.0 * kRadiansPerDegree)),
                                        static_cast<float>(width), 1.0f, 0.0f));
    EXPECT_EQ(packFrame(scene, 1.0, all).convention, glm::ivec4(2, 0, 0, 0));
    scene.lights[2].soft_edge_deg = 0.0;
    EXPECT_EQ(packLights(scene, all).spot[0].ramp.z, 0.0f) << "no edge: LearnOpenGL's hard cone";
}

TEST_F(GlVariants, ActiveShaderSourcesAreWhatTheLastDrawCompiled) {
    Renderer renderer;
    const ShaderSources before = renderer.activeShaderSources();
    EXPECT_TRUE(before.variant.empty() && before.vertex.empty() && before.fragment.empty());
    Scene scene = smallScene();
    scene.model = LightingModel::BlinnPhong;
    scene.options.convention = Convention::LearnOpenGL;
    renderer.renderImage(scene, 16, 16);
    const ShaderSources sources = renderer.activeShaderSources();
    EXPECT_EQ(sources.variant, renderer.stats().variant);
    EXPECT_EQ(sources.variant, "phong/blinn-phong D1 P1 S0 learnopengl");
    for (const std::string* stage : {&sources.vertex, &sources.fragment}) {
        EXPECT_EQ(stage->rfind("#version 410 core\n", 0), 0u) << "the version line comes first";
        for (const char* text : {"#define LIGHTING_MODEL 1\n", "#define CONVENTION_LEARNOPENGL 1\n",
                                 "#define NUM_POINT_LIGHTS 1\n", "#define SHADING_PHONG 1\n",
                                 "vec3 surfaceResponse(vec3 n, vec3 l, vec3 v)", "bool specularPasses(",
                                 "vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s)",
                                 "dot(n, safeNormalize(l + v))", "#line 1 1\n"})
            EXPECT_NE(stage->find(text), std::string::npos) << text;
        // Only the key's model file is compiled in: not Phong's r.v.
        EXPECT_EQ(stage->find("dot(2.0 * n_dot_l * n - l, v)"), std::string::npos);
        EXPECT_EQ(stage->find("#include"), std::string::npos) << "the includes are resolved";
    }
    EXPECT_NE(sources.vertex.find("void main()"), std::string::npos);
    EXPECT_NE(sources.fragment.find("layout(location = OUT_COLOR) out vec4 o_color;"), std::string::npos);
    // Exactly the text that was compiled: it compiles, and the defines are the key's.
    EXPECT_NE(sources.vertex.find(variantDefines(VariantKey{.model = LightingModel::BlinnPhong, .directional_lights = 1,
                                                            .point_lights = 1, .convention = Convention::LearnOpenGL})),
              std::string::npos);
    // A different scene's draw switches the sources with it.
    scene.shading = ShadingModel::Gouraud;
    scene.options.convention = Convention::Lecture;
    renderer.renderImage(scene, 16, 16);
    const ShaderSources gouraud = renderer.activeShaderSources();
    EXPECT_EQ(gouraud.variant, "gouraud/blinn-phong D1 P1 S0");
    EXPECT_NE(gouraud.vertex.find("#define SHADING_GOURAUD 1\n"), std::string::npos);
    EXPECT_NE(gouraud.vertex.find("#define CONVENTION_LECTURE 1\n"), std::string::npos);
}

TEST_F(GlVariants, SecondDrawOfTheSameKeyCompilesNothingAndUploadsNothing) {
    Renderer renderer;
    const Scene scene = smallScene();
    renderer.renderImage(scene, 32, 32);
    const DrawStats first = renderer.stats();
    EXPECT_EQ(first.programs_compiled, 1u);
    EXPECT_EQ(first.cache_hits, 0u);
    EXPECT_EQ(first.mesh_uploads, 1u);
    EXPECT_EQ(first.uniform_uploads, 3u);  // Frame, MaterialBlock, Lights
    EXPECT_EQ(first.variant, "phong/blinn-phong D1 P1 S0");

    renderer.renderImage(scene, 32, 32);
    const DrawStats second = renderer.stats();
    EXPECT_EQ(second.programs_compiled, 1u);
    EXPECT_EQ(second.cache_hits, 1u);
    EXPECT_EQ(second.mesh_uploads, 1u);
    EXPECT_EQ(second.uniform_uploads, 3u);

    // A light colour changes only the Lights block; the program and the mesh stay.
    Scene brighter = scene;
    brighter.lights[0].color = {0.9, 0.9, 0.9};
    renderer.renderImage(brighter, 32, 32);
    EXPECT_EQ(renderer.stats().programs_compiled, 1u);
    EXPECT_EQ(renderer.stats().uniform_uploads, 4u);
    EXPECT_EQ(renderer.stats().mesh_uploads, 1u);

    // A new mesh uploads once; a new shading model compiles once and (flat) uploads its expansion.
    Scene finer = brighter;
    finer.objects[0].mesh.detail = 16;
    renderer.renderImage(finer, 32, 32);
    EXPECT_EQ(renderer.stats().mesh_uploads, 2u);
    finer.shading = ShadingModel::Flat;
    renderer.renderImage(finer, 32, 32);
    renderer.renderImage(finer, 32, 32);
    EXPECT_EQ(renderer.stats().programs_compiled, 2u);
    EXPECT_EQ(renderer.stats().mesh_uploads, 3u);
    EXPECT_EQ(renderer.stats().variant, "flat/blinn-phong D1 P1 S0");
}

std::filesystem::path copyShadersToTemporaryFolder(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("shadelab-" + name + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                       "-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(dir);
    for (const EmbeddedShaderFile& file : embeddedShaderFiles())
        std::filesystem::copy_file(std::filesystem::path(SHADELAB_SHADER_SOURCE_DIR) / std::string(file.name),
                                   dir / std::string(file.name));
    return dir;
}

// Replaces line `line` (1-based) of `path` with `replacement`.
void replaceLine(const std::filesystem::path& path, int line, const std::string& replacement) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    ASSERT_LE(line, static_cast<int>(lines.size()));
    lines[static_cast<std::size_t>(line - 1)] = replacement;
    std::ofstream out(path, std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
}

int lineContaining(const std::filesystem::path& path, const std::string& needle) {
    std::ifstream in(path);
    int number = 0;
    for (std::string l; std::getline(in, l);) {
        ++number;
        if (l.find(needle) != std::string::npos) return number;
    }
    return 0;
}

TEST_F(GlVariants, FailedReloadKeepsTheLastGoodProgramAndNamesFileAndLine) {
    const std::filesystem::path dir = copyShadersToTemporaryFolder("reload");
    {
        Renderer renderer(dir);
        const Scene scene = smallScene();
        const Image good = renderer.renderImage(scene, 24, 24);
        const std::uint64_t compiled = renderer.stats().programs_compiled;

        const int line = lineContaining(dir / "lighting.glsl", "float specularPower(float x, float s) {");
        ASSERT_GT(line, 0);
        replaceLine(dir / "lighting.glsl", line + 1, "    x = clamp(x, 0.0, 1.0)  // missing semicolon");
        EXPECT_FALSE(renderer.reloadShadersFromDisk());
        const std::string& error = renderer.lastShaderError();
        // The error is reported on the broken line or the next token's line.
        const bool names_line = error.find("lighting.glsl:" + std::to_string(line + 1) + "(") != std::string::npos ||
                                error.find("lighting.glsl:" + std::to_string(line + 2) + "(") != std::string::npos;
        EXPECT_TRUE(names_line) << error;
        EXPECT_NE(error.find("shader 'phong/blinn-phong D1 P1 S0'"), std::string::npos) << error;

        // The last good program still draws, and nothing was recompiled.
        const Image after = renderer.renderImage(scene, 24, 24);
        EXPECT_EQ(after.pixels, good.pixels);
        EXPECT_EQ(renderer.stats().programs_compiled, compiled);

        // Fixing the file makes the reload succeed; the picture is the same.
        replaceLine(dir / "lighting.glsl", line + 1, "    x = clamp(x, 0.0, 1.0);");
        EXPECT_TRUE(renderer.reloadShadersFromDisk()) << renderer.lastShaderError();
        EXPECT_EQ(renderer.renderImage(scene, 24, 24).pixels, good.pixels);
    }
    std::filesystem::remove_all(dir);
}

TEST_F(GlVariants, DrawNeverThrowsForABrokenShaderButRenderImageDoes) {
    const std::filesystem::path dir = copyShadersToTemporaryFolder("broken");
    {
        replaceLine(dir / "surface.frag", lineContaining(dir / "surface.frag", "void main() {"), "void main() { broken");
        Renderer renderer(dir);
        Framebuffer framebuffer = Framebuffer::create();
        Renderbuffer color = Renderbuffer::create(GL_RGBA8, 8, 8);
        Renderbuffer depth = Renderbuffer::create(GL_DEPTH_COMPONENT24, 8, 8);
        framebuffer.attach(GL_COLOR_ATTACHMENT0, color);
        framebuffer.attach(GL_DEPTH_ATTACHMENT, depth);
        framebuffer.checkComplete();
        EXPECT_NO_THROW(renderer.draw(smallScene(), Viewport{0, 0, 8, 8}));
        EXPECT_NE(renderer.lastShaderError().find("surface.frag:"), std::string::npos) << renderer.lastShaderError();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        EXPECT_THROW(renderer.renderImage(smallScene(), 8, 8), ShaderError);
    }
    std::filesystem::remove_all(dir);
}

TEST_F(GlVariants, ReloadWithoutShaderDirExplainsWhy) {
    Renderer renderer;
    EXPECT_FALSE(renderer.reloadShadersFromDisk());
    EXPECT_NE(renderer.lastShaderError().find("embedded"), std::string::npos);
}

// RGB only: the programs compared here agree on alpha by construction.
double maxAbsDifference(const Image& a, const Image& b) { return testing::largestDifference(a, b, 3); }

TEST_F(GlVariants, GenericProgramMatchesTheSpecialisedOnes) {
    Scene scene = smallScene();
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0, 3.0, 1.0};
    spot.direction = {0.0, -1.0, -0.3};
    spot.attenuation = {1.0, 0.1, 0.02};
    spot.cutoff_deg = 30.0;
    spot.exponent = 2.0;
    spot.soft_edge_deg = 5.0;
    scene.lights.push_back(spot);
    scene.lights[0].attenuation = {1.0, 0.05, 0.01};
    Renderer renderer;
    double largest = 0.0;
    struct Lighting {
        LightingModel model;
        SpecularApprox approx;
        bool energy;
        bool ambient;
    };
    const Lighting lightings[] = {{LightingModel::Phong, SpecularApprox::Pow, false, true},
                                  {LightingModel::BlinnPhong, SpecularApprox::Schlick, true, true},
                                  {LightingModel::BlinnPhong, SpecularApprox::SphericalGaussian, false, false}};
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (const Lighting& lighting : lightings) {
            scene.shading = shading;
            scene.model = lighting.model;
            scene.options.specular_approx = lighting.approx;
            scene.options.energy_normalized = lighting.energy;
            scene.options.terms.ambient = lighting.ambient;
            renderer.options().specialize = true;
            const Image specialised = renderer.renderImage(scene, 40, 40);
            renderer.options().specialize = false;
            const Image generic = renderer.renderImage(scene, 40, 40);
            EXPECT_EQ(renderer.stats().variant, std::string(toString(shading)) + " generic");
            const double difference = maxAbsDifference(specialised, generic);
            EXPECT_LE(difference, 1e-5) << toString(shading) << " " << toString(lighting.model) << " "
                                        << toString(lighting.approx);
            largest = std::max(largest, difference);
        }
    std::cout << "[ generic  ] largest |generic - specialised| = " << largest << "\n";
}

TEST_F(GlVariants, CullingLeavesTheImageWithinHalfAnEightBitStep) {
    Scene scene = smallScene();
    Light far_point;
    far_point.type = LightType::Point;
    far_point.position = {30.0, 0.0, 30.0};
    far_point.attenuation = {1.0, 0.5, 0.5};
    Light spot_away;
    spot_away.type = LightType::Spot;
    spot_away.position = {0.0, 3.0, 0.0};
    spot_away.direction = {0.0, 1.0, 0.0};
    spot_away.cutoff_deg = 40.0;
    scene.lights.push_back(far_point);
    scene.lights.push_back(spot_away);
    Renderer renderer;
    renderer.options().cull_lights = true;
    const Image culled = renderer.renderImage(scene, 48, 48);
    EXPECT_EQ(renderer.stats().lights_culled, 2);
    EXPECT_EQ(renderer.stats().lights_drawn, 2);
    EXPECT_EQ(renderer.stats().variant, "phong/blinn-phong D1 P1 S0");
    renderer.options().cull_lights = false;
    const Image all = renderer.renderImage(scene, 48, 48);
    EXPECT_EQ(renderer.stats().lights_culled, 0);
    EXPECT_EQ(renderer.stats().lights_drawn, 4);
    EXPECT_LE(maxAbsDifference(culled, all), kCullThreshold);
}

TEST_F(GlVariants, DrawRestoresStateAndMarkersOnlyInDraw) {
    Scene scene = smallScene();
    scene.lights[0].position = {0.5, 0.3, 2.5};  // in front of the sphere, inside the view
    scene.lights[0].color = {1.0, 0.0, 0.0};
    const int size = 64;
    Framebuffer framebuffer = Framebuffer::create();
    Texture2D color = Texture2D::create(GL_RGBA32F, size, size);
    Renderbuffer depth = Renderbuffer::create(GL_DEPTH_COMPONENT24, size, size);
    framebuffer.attach(GL_COLOR_ATTACHMENT0, color);
    framebuffer.attach(GL_DEPTH_ATTACHMENT, depth);
    framebuffer.checkComplete();

    Renderer renderer;
    renderer.options().draw_light_markers = true;
    glViewport(1, 2, 3, 4);
    glDisable(GL_DEPTH_TEST);
    renderer.draw(scene, Viewport{0, 0, size, size});
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[0], 1);
    EXPECT_EQ(viewport[3], 4);
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    GLint program = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    EXPECT_EQ(program, 0);

    // Where the light projects, draw() shows the marker (pure red); renderImage shows the surface.
    const glm::vec4 clip = packFrame(scene, 1.0, {}).clip_from_relative *
                           glm::vec4(glm::vec3(scene.lights[0].position - scene.camera.eye), 1.0f);
    const int px = static_cast<int>((clip.x / clip.w * 0.5 + 0.5) * size);
    const int py = static_cast<int>((clip.y / clip.w * 0.5 + 0.5) * size);
    glm::vec4 marker{};
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(px, py, 1, 1, GL_RGBA, GL_FLOAT, &marker);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    EXPECT_EQ(marker, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    const Image image = renderer.renderImage(scene, size, size);
    EXPECT_NE(image.at(px, size - 1 - py), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
}

TEST_F(GlVariants, BadSizesAndTooManyLightsAreRefused) {
    Renderer renderer;
    Scene scene = smallScene();
    EXPECT_THROW(renderer.renderImage(scene, 0, 10), std::invalid_argument);
    EXPECT_THROW(renderer.renderImage(scene, 10, 1 << 20), std::invalid_argument);
    EXPECT_THROW(renderer.draw(scene, Viewport{0, 0, 0, 5}), std::invalid_argument);
    scene.lights.assign(gl_interface::kMaxLights + 1, scene.lights[0]);
    EXPECT_THROW(renderer.renderImage(scene, 8, 8), std::invalid_argument);
    scene.lights.resize(gl_interface::kMaxLights);
    EXPECT_NO_THROW(renderer.renderImage(scene, 8, 8));
    scene.objects[0].material.shininess = -1.0;
    try {
        renderer.renderImage(scene, 8, 8);
        FAIL() << "a negative shininess rendered";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("material.shininess"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace shadelab::gl
