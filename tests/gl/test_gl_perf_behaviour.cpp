// What the renderer skips, checked by behaviour, never by time: a cache hit compiles
// nothing, an unchanged scene uploads nothing, culled lights change no pixel by more than 1/255, the
// specialised key drops the terms a scene does not need, back-face culling changes no pixel, the
// constant-colour floor is exactly k_d, precompile() leaves nothing to compile, and renderImage's alpha
// is coverage. Speed itself is measured by shadelab-bench (docs/performance.md), not here.
#include "face_culling.h"
#include "shadelab/lighting_models.h"
#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "light_culling.h"
#include "program_cache.h"
#include "shader_variant.h"
#include "shadelab/mesh.h"
#include "gl_test.h"
#include "image_compare.h"
#include "test_lights.h"
#include "shadelab/reference.h"
#include "shadelab/renderer.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace shadelab {
namespace {

using testing::largestDifference;

class GlPerfBehaviour : public GlTest {};

constexpr int kSize = 48;

// `scene` drawn by `renderer` with every light, then with light culling; afterwards the renderer's
// stats describe the culled frame.
struct CullingRun {
    Image all;
    Image culled;
};
CullingRun renderWithAndWithoutCulling(Renderer& renderer, const Scene& scene) {
    renderer.options().cull_lights = false;
    CullingRun run{renderer.renderImage(scene, kSize, kSize), {}};
    renderer.options().cull_lights = true;
    run.culled = renderer.renderImage(scene, kSize, kSize);
    return run;
}

// This suite names the colour before the attenuation.
Light pointLight(const Vec3& position, const Vec3& color, const Attenuation& attenuation = {}) {
    return testing::pointLight(position, attenuation, color);
}

// A lit sphere with one point light near it and a directional fill light.
Scene litSphere() {
    Scene s;
    s.objects[0].mesh = {MeshShape::Sphere, 12, {}};
    s.camera.eye = {0.0, 0.0, 3.5};
    s.objects[0].material.shininess = 24.0;
    s.lights = {pointLight({2.0, 2.0, 2.5}, {0.9, 0.8, 0.7}, {1.0, 0.09, 0.032})};
    Light fill;
    fill.type = LightType::Directional;
    fill.direction = {1.0, -0.5, -1.0};
    fill.color = {0.2, 0.25, 0.3};
    s.lights.push_back(fill);
    return s;
}

// litSphere plus lights that cannot reach the object: attenuated point lights far away, a spot light
// whose cone points away from the sphere, and a dim far light with a strong quadratic falloff.
Scene withFarLights(Scene s) {
    for (int i = 0; i < 6; ++i) {
        const double angle = 1.05 * i;
        s.lights.push_back(pointLight({600.0 * std::cos(angle), 4.0, 600.0 * std::sin(angle)}, {1.0, 1.0, 1.0},
                                      {1.0, 0.09, 0.032}));
    }
    Light away;
    away.type = LightType::Spot;
    away.position = {0.0, 3.0, 0.0};
    away.direction = {0.0, 1.0, 0.0};  // travels up, away from the sphere below it
    away.cutoff_deg = 20.0;
    away.color = {3.0, 3.0, 3.0};
    s.lights.push_back(away);
    s.lights.push_back(pointLight({0.0, -40.0, 0.0}, {0.5, 0.5, 0.5}, {1.0, 0.0, 1.0}));
    return s;
}

std::size_t coveredPixels(const Image& image) {
    return static_cast<std::size_t>(
        std::count_if(image.pixels.begin(), image.pixels.end(), [](const glm::vec4& p) { return p.a > 0.5f; }));
}

TEST_F(GlPerfBehaviour, ACacheHitCompilesNothing) {
    Renderer renderer;
    const Scene scene = litSphere();
    renderer.renderImage(scene, kSize, kSize);
    const DrawStats first = renderer.stats();
    EXPECT_EQ(first.programs_compiled, 1u);
    for (int i = 0; i < 3; ++i) renderer.renderOffscreen(scene, kSize, kSize);
    renderer.draw(scene, Viewport{0, 0, GlContext::kDefaultBufferSize, GlContext::kDefaultBufferSize});
    EXPECT_EQ(renderer.stats().programs_compiled, first.programs_compiled);
    EXPECT_EQ(renderer.stats().cache_hits, first.cache_hits + 4);
    // A value that is a uniform (not in the key) must not compile either.
    Scene brighter = scene;
    brighter.lights[0].color *= 1.5;
    brighter.objects[0].material.shininess = 80.0;
    renderer.renderImage(brighter, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, first.programs_compiled);
}

TEST_F(GlPerfBehaviour, AnUnchangedSceneUploadsNoUniformsAndNoMesh) {
    Renderer renderer;
    const Scene scene = litSphere();
    renderer.renderImage(scene, kSize, kSize);
    const DrawStats first = renderer.stats();
    EXPECT_EQ(first.mesh_uploads, 1u);
    EXPECT_EQ(first.uniform_uploads, 3u);  // frame, material, lights: each once
    for (int i = 0; i < 3; ++i) renderer.renderOffscreen(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().mesh_uploads, first.mesh_uploads);
    EXPECT_EQ(renderer.stats().uniform_uploads, first.uniform_uploads);

    // One light's colour changes: only the lights block goes up again, the mesh stays.
    Scene changed = scene;
    changed.lights[0].color.x = 0.5;
    renderer.renderOffscreen(changed, kSize, kSize);
    EXPECT_EQ(renderer.stats().uniform_uploads, first.uniform_uploads + 1);
    EXPECT_EQ(renderer.stats().mesh_uploads, first.mesh_uploads);
    // A new mesh detail uploads the mesh once.
    changed.objects[0].mesh.detail = 20;
    renderer.renderOffscreen(changed, kSize, kSize);
    renderer.renderOffscreen(changed, kSize, kSize);
    EXPECT_EQ(renderer.stats().mesh_uploads, first.mesh_uploads + 1);
}

TEST_F(GlPerfBehaviour, CulledLightsChangeNoPixelByMoreThanOneIn255) {
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong}) {
            Scene scene = withFarLights(litSphere());
            scene.shading = shading;
            scene.model = model;
            scene.options.energy_normalized = model == LightingModel::BlinnPhong;  // a larger specular bound
            Renderer renderer;
            renderer.options().cull_lights = false;
            const Image all = renderer.renderImage(scene, kSize, kSize);
            EXPECT_EQ(renderer.stats().lights_culled, 0);
            renderer.options().cull_lights = true;
            const Image culled = renderer.renderImage(scene, kSize, kSize);
            EXPECT_EQ(renderer.stats().lights_culled, 8) << toString(shading) << " " << toString(model);
            EXPECT_EQ(renderer.stats().lights_drawn, 2);
            const double difference = largestDifference(all, culled);
            EXPECT_LE(difference, 1.0 / 255.0) << toString(shading) << " " << toString(model);
            // The far lights do light the object a little: culling is not comparing equal images.
            EXPECT_GT(difference, 0.0) << toString(shading) << " " << toString(model);
        }
}

TEST_F(GlPerfBehaviour, ManyLightsBelowTheThresholdAreCulledOnlyWhileTheirSumStaysBelowIt) {
    // Each of these 14 lights alone is below 1/510, but not all of them together.
    Scene scene = litSphere();
    for (int i = 0; i < 14; ++i) {
        const double angle = 0.45 * i;
        scene.lights.push_back(pointLight({150.0 * std::cos(angle), 2.0, 150.0 * std::sin(angle)}, {1.0, 1.0, 1.0},
                                          {1.0, 0.09, 0.032}));
    }
    const BoundingSphere sphere = gl::worldBoundingSphere(boundingSphere(buildMesh(scene.objects[0].mesh)), scene.objects[0].transform);
    double sum_of_far = 0.0;
    for (std::size_t i = 2; i < scene.lights.size(); ++i) {
        const double bound = gl::maxContribution(scene, scene.lights[i], sphere);
        EXPECT_LT(bound, gl::kCullThreshold);
        sum_of_far += bound;
    }
    ASSERT_GT(sum_of_far, gl::kCullThreshold);
    const gl::LightCulling culling = gl::selectLights(scene, sphere, true);
    EXPECT_GT(culling.culled, 0);
    EXPECT_LT(culling.culled, 14);
    EXPECT_LT(culling.culled_bound, gl::kCullThreshold);

    Renderer renderer;
    const Image culled = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().lights_culled, culling.culled);
    renderer.options().cull_lights = false;
    const Image all = renderer.renderImage(scene, kSize, kSize);
    EXPECT_LE(largestDifference(all, culled), 1.0 / 255.0);
}

// ---------------------------------------------------------------------------------------------
// Light culling under the conventions switch (docs/conventions.md): the bound of light_culling.h must
// hold for OpenGL's per-light ambient, which needs no n.l, and for LearnOpenGL's gate-free specular and
// exponent-free cone.

TEST_F(GlPerfBehaviour, AnAmbientOnlyOpenGLLightIsDrawnWhileItReachesTheObject) {
    // No colour, only a per-light ambient: nothing under the lecture, k_a a / A(d) under OpenGL.
    Scene scene = litSphere();
    Light ambient_only = pointLight({0.0, -3.0, 1.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.2});
    ambient_only.ambient = {1.5, 1.5, 1.5};
    scene.lights.push_back(ambient_only);
    const BoundingSphere sphere = gl::worldBoundingSphere(boundingSphere(buildMesh(scene.objects[0].mesh)), scene.objects[0].transform);
    EXPECT_EQ(gl::maxContribution(scene, ambient_only, sphere), 0.0) << "the lecture ignores Light::ambient";
    scene.options.convention = Convention::OpenGL;
    const double nearest = glm::length(ambient_only.position - sphere.center) - sphere.radius;
    EXPECT_NEAR(gl::maxContribution(scene, ambient_only, sphere),
                1.5 * std::max({scene.objects[0].material.ambient.x, scene.objects[0].material.ambient.y, scene.objects[0].material.ambient.z}) /
                    attenuationAt(ambient_only.attenuation, nearest),
                1e-12);

    for (Convention convention : {Convention::Lecture, Convention::OpenGL}) {
        scene.options.convention = convention;
        Renderer renderer;
        const auto [all, culled] = renderWithAndWithoutCulling(renderer, scene);
        const bool opengl = convention == Convention::OpenGL;
        EXPECT_EQ(renderer.stats().lights_culled, opengl ? 0 : 1) << toString(convention);
        EXPECT_EQ(renderer.stats().lights_drawn, opengl ? 3 : 2) << toString(convention);
        EXPECT_LE(largestDifference(all, culled), 1.0 / 255.0) << toString(convention);
        // The light really lights the object under OpenGL (and not under the lecture): leaving it out
        // changes the image.
        Scene without = scene;
        without.lights.pop_back();
        const double its_share = largestDifference(all, renderer.renderImage(without, kSize, kSize));
        if (opengl) {
            EXPECT_GT(its_share, 0.05);
        } else {
            EXPECT_LE(its_share, 1e-6);  // two programs (P2 and P1) may round differently, nothing more
        }
    }
    // Far away its ambient falls below the threshold and it is culled, changing no pixel visibly.
    scene.options.convention = Convention::OpenGL;
    scene.lights.back().position = {0.0, -300.0, 0.0};
    Renderer renderer;
    const Image culled = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().lights_culled, 1);
    renderer.options().cull_lights = false;
    EXPECT_LE(largestDifference(renderer.renderImage(scene, kSize, kSize), culled), 1.0 / 255.0);
}

TEST_F(GlPerfBehaviour, ALearnOpenGLSpotIsNotCulledByTheExponentItIgnores) {
    // A spot with exponent 200 whose cone reaches the sphere only 15 degrees or more off its axis:
    // cos(15 deg)^200 ~ 1e-3 leaves the classic spot below the threshold, while LearnOpenGL's ramp
    // (no exponent) lights that part of the sphere fully.
    Scene scene = litSphere();
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0, 5.0, 0.0};
    const double degrees = std::acos(-1.0) / 180.0;
    // Angle to the centre = 15 deg + the sphere's angular radius asin(r / 5).
    const BoundingSphere sphere = gl::worldBoundingSphere(boundingSphere(buildMesh(scene.objects[0].mesh)), scene.objects[0].transform);
    const double aim = 15.0 * degrees + std::asin(sphere.radius / glm::length(spot.position - sphere.center));
    spot.direction = {std::sin(aim), -std::cos(aim), 0.0};
    spot.cutoff_deg = 25.0;
    spot.soft_edge_deg = 10.0;
    spot.exponent = 200.0;
    spot.color = {1.0, 1.0, 1.0};
    scene.lights.push_back(spot);
    EXPECT_LT(gl::maxContribution(scene, spot, sphere), gl::kCullThreshold);
    scene.options.convention = Convention::LearnOpenGL;
    EXPECT_GT(gl::maxContribution(scene, spot, sphere), 1.0);

    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        scene.options.convention = convention;
        Renderer renderer;
        const auto [all, culled] = renderWithAndWithoutCulling(renderer, scene);
        const bool learnopengl = convention == Convention::LearnOpenGL;
        EXPECT_EQ(renderer.stats().lights_culled, learnopengl ? 0 : 1) << toString(convention);
        EXPECT_LE(largestDifference(all, culled), 1.0 / 255.0) << toString(convention);
        if (learnopengl) {
            Scene without = scene;
            without.lights.pop_back();
            EXPECT_GT(largestDifference(all, renderer.renderImage(without, kSize, kSize)), 0.05);
        }
    }
}

TEST_F(GlPerfBehaviour, TheCullingBoundHoldsUnderEveryConvention) {
    // The reference's own colour of one light, sampled over the sphere with front- and back-facing
    // normals, normals turned toward and away from the light, and eyes on every side (LearnOpenGL puts
    // highlights where n.l < 0; OpenGL's ambient needs no n.l at all), never exceeds the bound.
    Scene scene = litSphere();
    scene.ambient_light = {0.0, 0.0, 0.0};  // only the light's own contribution is bounded
    scene.objects[0].material.shininess = 6.0;
    scene.options.energy_normalized = true;
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.5, 2.5, 0.3};
    spot.direction = {-0.2, -1.0, 0.1};
    spot.cutoff_deg = 35.0;
    spot.soft_edge_deg = 12.0;
    spot.exponent = 4.0;
    spot.attenuation = {0.5, 0.2, 0.1};
    spot.ambient = {0.8, 0.6, 0.4};
    Light point = pointLight({1.8, -0.4, 0.9}, {0.9, 0.8, 0.7}, {0.7, 0.1, 0.05});
    point.ambient = {0.3, 0.3, 0.6};
    const BoundingSphere sphere{{0.2, 0.1, -0.1}, 0.8};
    const Vec3 eyes[] = {{0.0, 0.0, 5.0}, {5.0, 0.0, 0.0}, {0.0, -5.0, 0.0}, {-3.0, 3.0, -3.0}};
    for (Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL})
        for (LightingModel model : {LightingModel::Phong, LightingModel::BlinnPhong})
            for (const Light& light : {spot, point}) {
                scene.options.convention = convention;
                scene.model = model;
                scene.lights = {light};
                const double bound = gl::maxContribution(scene, light, sphere);
                double largest = 0.0;
                for (int i = 0; i < 1500; ++i) {
                    const double u = (i % 39) / 38.0, w = (i / 39) / 39.0;
                    const double theta = std::acos(1.0 - 2.0 * u), phi = 2.0 * std::acos(-1.0) * w;
                    const Vec3 dir{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
                    const Vec3 p = sphere.center + dir * sphere.radius;
                    const Vec3 to_light = glm::normalize(light.position - p);
                    const Vec3 sideways = glm::normalize(glm::cross(to_light, Vec3{0.3, 0.9, 0.1}));
                    for (const Vec3& n : {dir, -dir, to_light, -to_light, glm::normalize(sideways - 0.2 * to_light)})
                        for (const Vec3& eye : eyes) {
                            const Vec3 c = shadeColor(scene, p, n, eye);
                            largest = std::max({largest, c.x, c.y, c.z});
                        }
                    // The eye in the mirror direction of a normal just past the terminator: the largest
                    // gate-free highlight on the unlit side.
                    const Vec3 n = glm::normalize(sideways - 0.05 * to_light);
                    const Vec3 mirror = 2.0 * glm::dot(n, to_light) * n - to_light;
                    const Vec3 c = shadeColor(scene, p, n, p + 3.0 * mirror);
                    largest = std::max({largest, c.x, c.y, c.z});
                }
                const std::string what = std::string(toString(convention)) + " " + toString(model) + " " +
                                         toString(light.type);
                EXPECT_GT(largest, 0.0) << what;
                EXPECT_LE(largest, bound + 1e-12) << what << ": largest sampled " << largest << ", bound " << bound;
            }
}

TEST_F(GlPerfBehaviour, ChangingTheConventionOrTheViewerUploadsUniformsAndSwitchesTheProgram) {
    Renderer renderer;
    Scene scene = litSphere();
    scene.lights[0].ambient = {0.4, 0.4, 0.4};
    const Image lecture = renderer.renderImage(scene, kSize, kSize);
    const DrawStats first = renderer.stats();
    EXPECT_EQ(first.variant.find("opengl"), std::string::npos) << first.variant;

    // OpenGL with a per-light ambient: a new program, and the Frame (convention) and Lights (ambient)
    // blocks go up again; the material and the mesh stay.
    scene.options.convention = Convention::OpenGL;
    const Image opengl = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, first.programs_compiled + 1);
    EXPECT_EQ(renderer.stats().uniform_uploads, first.uniform_uploads + 2);
    EXPECT_EQ(renderer.stats().mesh_uploads, first.mesh_uploads);
    EXPECT_EQ(renderer.stats().variant, "phong/blinn-phong D1 P1 S0 att opengl light-ambient");
    EXPECT_GT(largestDifference(lecture, opengl), 0.01);

    // The non-local viewer: another program, only the Frame block (its flag) changes.
    scene.options.local_viewer = false;
    const Image infinite = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, first.programs_compiled + 2);
    EXPECT_EQ(renderer.stats().uniform_uploads, first.uniform_uploads + 3);
    EXPECT_EQ(renderer.stats().variant, "phong/blinn-phong D1 P1 S0 att opengl light-ambient infinite-viewer");
    EXPECT_GT(largestDifference(opengl, infinite), 1e-3);

    // Back to the lecture: a cache hit, the blocks as they were, the first image exactly.
    scene.options.convention = Convention::Lecture;
    const Image again = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, first.programs_compiled + 2);
    EXPECT_EQ(renderer.stats().uniform_uploads, first.uniform_uploads + 5);
    EXPECT_EQ(largestDifference(lecture, again), 0.0);

    // The generic program follows the same switch through its uniforms, without compiling.
    renderer.options().specialize = false;
    const Image generic_lecture = renderer.renderImage(scene, kSize, kSize);
    const std::uint64_t generic_compiles = renderer.stats().programs_compiled;
    scene.options.convention = Convention::OpenGL;
    const Image generic_opengl = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, generic_compiles);
    EXPECT_LE(largestDifference(generic_opengl, infinite), 1e-5);
    EXPECT_LE(largestDifference(generic_lecture, lecture), 1e-5);
}

TEST_F(GlPerfBehaviour, SixtyFourLightsOfWhichFourReachDrawOnlyTheFour) {
    Scene scene = litSphere();
    scene.lights.resize(1);
    for (int i = 0; i < 3; ++i) scene.lights.push_back(pointLight({-2.0 + i, 2.0, 2.0}, {0.3, 0.3, 0.3}));
    for (int i = 0; i < 60; ++i)
        scene.lights.push_back(pointLight({2000.0 * std::cos(0.1 * i), 5.0, 2000.0 * std::sin(0.1 * i)},
                                          {1.0, 1.0, 1.0}, {1.0, 0.09, 0.032}));
    Renderer renderer;
    const Image many = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().lights_drawn, 4);
    EXPECT_EQ(renderer.stats().lights_culled, 60);
    EXPECT_NE(renderer.stats().variant.find("P4"), std::string::npos) << renderer.stats().variant;
    Scene four = scene;
    four.lights.resize(4);
    EXPECT_LE(largestDifference(many, renderer.renderImage(four, kSize, kSize)), 1.0 / 255.0);
    // Without culling every enabled light counts against the limit, with a message that says so.
    renderer.options().cull_lights = false;
    try {
        renderer.renderImage(scene, kSize, kSize);
        FAIL() << "64 lights drawn without culling";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("scene.lights: 64 enabled lights"), std::string::npos) << e.what();
    }
}

TEST_F(GlPerfBehaviour, TheSpecialisedKeyDropsAttenuationAndZeroTerms) {
    Renderer renderer;
    Scene scene = litSphere();
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().variant, "phong/blinn-phong D1 P1 S0 att");

    scene.lights[0].attenuation = {};  // A = 1: no attenuation code
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().variant, "phong/blinn-phong D1 P1 S0");

    scene.objects[0].material.specular = {0.0, 0.0, 0.0};  // k_s = 0: no lobe, and the model no longer matters
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().variant, "phong no-specular D1 P1 S0");
    const std::uint64_t compiles = renderer.stats().programs_compiled;
    scene.model = LightingModel::Phong;
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, compiles) << "the lobe-free program depends on no model";

    scene.objects[0].material.ambient = {0.0, 0.0, 0.0};  // k_a = 0
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().variant, "phong no-specular D1 P1 S0 no-ambient");
    scene.objects[0].material.ambient = {0.2, 0.2, 0.2};
    scene.ambient_light = {0.0, 0.0, 0.0};  // I_a = 0 drops it as well
    renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().variant, "phong no-specular D1 P1 S0 no-ambient");
}

TEST_F(GlPerfBehaviour, SpecialisedAndGenericProgramsDrawTheSameImage) {
    Scene scene = withFarLights(litSphere());
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {-1.5, 1.5, 2.0};
    spot.direction = -spot.position;
    spot.cutoff_deg = 30.0;
    spot.exponent = 3.0;
    spot.soft_edge_deg = 4.0;
    scene.lights.push_back(spot);
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (SpecularApprox approx : {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian}) {
            scene.shading = shading;
            scene.options.specular_approx = approx;
            Renderer renderer;
            const Image specialised = renderer.renderImage(scene, kSize, kSize);
            renderer.options().specialize = false;
            const Image generic = renderer.renderImage(scene, kSize, kSize);
            EXPECT_NE(renderer.stats().variant.find("generic"), std::string::npos);
            // Same formulas in float; only the compiler's constant folding differs.
            EXPECT_LE(largestDifference(specialised, generic), 2e-5) << toString(shading) << " " << toString(approx);
        }
}

TEST_F(GlPerfBehaviour, TheConstantColourVariantWritesKdOverTheSameCoverage) {
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        Scene scene = litSphere();
        scene.shading = shading;
        scene.objects[0].material.diffuse = {0.25, 0.5, 0.75};
        Renderer renderer;
        const Image lit = renderer.renderImage(scene, kSize, kSize);
        const std::string lit_variant = renderer.stats().variant;
        const std::uint64_t lit_compiles = renderer.stats().programs_compiled;
        renderer.options().constant_color = true;
        const Image flat_colour = renderer.renderImage(scene, kSize, kSize);
        // The lit program's key with the floor's switch: the same vertex stage, a second program.
        EXPECT_EQ(renderer.stats().variant, lit_variant + " constant-colour");
        EXPECT_EQ(renderer.stats().programs_compiled, lit_compiles + 1);
        ASSERT_GT(coveredPixels(flat_colour), 0u);
        for (std::size_t i = 0; i < lit.pixels.size(); ++i) {
            const glm::vec4& p = flat_colour.pixels[i];
            ASSERT_EQ(p.a, lit.pixels[i].a) << "pixel " << i << ": coverage differs from the lit render";
            if (p.a > 0.5f) {
                ASSERT_EQ(glm::vec3(p), glm::vec3(0.25f, 0.5f, 0.75f)) << "pixel " << i;
            }
        }
    }
}

TEST_F(GlPerfBehaviour, ConstantColourAndOneSidedProgramsCompile) {
    const gl::ShaderLibrary library = gl::ShaderLibrary::embedded();
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong})
        for (bool debug : {false, true}) {
            const gl::VariantKey key{.shading = shading, .point_lights = 1, .debug_outputs = debug, .constant_color = true};
            EXPECT_NE(gl::variantDefines(key).find("#define CONSTANT_COLOR 1"), std::string::npos);
            EXPECT_NO_THROW(gl::buildSurfaceProgram(library, key)) << key.describe();
        }
    for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud}) {
        const gl::VariantKey key{.shading = shading, .point_lights = 2, .one_sided = true};
        EXPECT_NE(gl::variantDefines(key).find("#define ONE_SIDED 1"), std::string::npos);
        EXPECT_NO_THROW(gl::buildSurfaceProgram(library, key)) << key.describe();
    }
    EXPECT_EQ((gl::VariantKey{.one_sided = true}.bits()), (gl::VariantKey{}.bits())) << "Phong shading is never one-sided";
    // The floor is its lit key plus one switch: a different program, but never a capture one.
    const gl::VariantKey lit{.point_lights = 3};
    const gl::VariantKey floor_key{.point_lights = 3, .constant_color = true};
    EXPECT_NE(floor_key.bits(), lit.bits());
    EXPECT_FALSE((gl::VariantKey{.shading = ShadingModel::Gouraud, .capture_vertices = true, .constant_color = true})
                     .normalized()
                     .constant_color);
}

TEST_F(GlPerfBehaviour, RenderImageAlphaIsCoverage) {
    Renderer renderer;
    Scene scene = litSphere();
    scene.background = {0.1, 0.2, 0.3};
    const Image image = renderer.renderImage(scene, kSize, kSize);
    std::size_t covered = 0, background = 0;
    for (const glm::vec4& p : image.pixels) {
        if (p.a == 1.0f) {
            ++covered;
        } else {
            ASSERT_EQ(p.a, 0.0f);
            ASSERT_EQ(glm::vec3(p), glm::vec3(0.1f, 0.2f, 0.3f));
            ++background;
        }
    }
    EXPECT_GT(covered, 0u);
    EXPECT_GT(background, 0u);
    EXPECT_EQ(image.at(0, 0).a, 0.0f);                   // a corner is background
    EXPECT_EQ(image.at(kSize / 2, kSize / 2).a, 1.0f);  // the centre is the sphere
    EXPECT_EQ(renderer.renderDebug(scene, kSize, kSize).color.pixels, image.pixels);
}

TEST_F(GlPerfBehaviour, ClosedMeshesAreRecognisedAndOpenOnesAreNot) {
    EXPECT_TRUE(gl::isClosedOutward(buildMesh({MeshShape::Sphere, 8, {}})));
    EXPECT_TRUE(gl::isClosedOutward(buildMesh({MeshShape::Icosphere, 2, {}})));
    EXPECT_TRUE(gl::isClosedOutward(buildMesh({MeshShape::Cube, 3, {}})));
    EXPECT_TRUE(gl::isClosedOutward(buildMesh({MeshShape::Torus, 12, {}})));
    EXPECT_FALSE(gl::isClosedOutward(buildMesh({MeshShape::Plane, 4, {}})));
    MeshData inside_out = buildMesh({MeshShape::Sphere, 8, {}});
    for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) std::swap(inside_out.indices[t], inside_out.indices[t + 1]);
    EXPECT_FALSE(gl::isClosedOutward(inside_out)) << "inward winding: the visible side would be culled";
    MeshData holed = buildMesh({MeshShape::Sphere, 8, {}});
    holed.indices.resize(holed.indices.size() - 3);
    holed.triangle_polygon.pop_back();
    EXPECT_FALSE(gl::isClosedOutward(holed));
}

TEST_F(GlPerfBehaviour, BackFaceCullingAndTheConvexDepthSkipChangeNoPixel) {
    struct Case {
        MeshDesc mesh;
        Vec3 eye;
        bool expect_culled;
        bool expect_no_depth;  // convex as well: the offscreen render needs no depth buffer
    };
    const Case cases[] = {
        {{MeshShape::Sphere, 12, {}}, {0.0, 0.0, 3.5}, true, true},
        {{MeshShape::Icosphere, 2, {}}, {1.0, -2.0, 3.0}, true, true},
        {{MeshShape::Cube, 2, {}}, {2.0, 1.5, 3.0}, true, true},
        {{MeshShape::Torus, 16, {}}, {0.0, 2.5, 2.5}, true, false},     // closed, not convex
        {{MeshShape::Plane, 2, {}}, {0.0, 2.0, 2.0}, false, false},     // open: both sides are drawn
        {{MeshShape::Sphere, 12, {}}, {0.0, 0.0, 0.3}, false, false},   // from inside: the inside shows
    };
    for (const Case& c : cases)
        for (ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
            Scene scene = litSphere();
            scene.objects[0].mesh = c.mesh;
            scene.shading = shading;
            scene.camera.eye = c.eye;
            scene.objects[0].transform.rotate_deg = {10.0, 20.0, 0.0};
            scene.objects[0].transform.scale = {1.0, 0.8, -1.2};  // mirrored: the winding flips, the culling must not
            Renderer renderer;
            renderer.options().cull_back_faces = false;
            const Image both = renderer.renderImage(scene, kSize, kSize);
            EXPECT_FALSE(renderer.stats().back_faces_culled);
            renderer.options().cull_back_faces = true;
            const Image front = renderer.renderImage(scene, kSize, kSize);
            EXPECT_EQ(renderer.stats().back_faces_culled, c.expect_culled) << toString(c.mesh.shape);
            EXPECT_EQ(renderer.stats().depth_test_skipped, c.expect_no_depth) << toString(c.mesh.shape);
            // Culled back faces need no back-side colour: flat and Gouraud then use a program that
            // lights one side only (a second compile); Phong shading has no vertex colours to halve.
            const bool one_sided = c.expect_culled && shading != ShadingModel::Phong;
            EXPECT_EQ(renderer.stats().programs_compiled, one_sided ? 2u : 1u)
                << toString(c.mesh.shape) << " " << toString(shading);
            EXPECT_GT(coveredPixels(front), 0u) << toString(c.mesh.shape);
            EXPECT_EQ(largestDifference(both, front), 0.0) << toString(c.mesh.shape) << " " << toString(shading);
            // The debug outputs too (position, normal, polygon id): the same fragments won.
            const DebugImages debug_front = renderer.renderDebug(scene, kSize, kSize);
            renderer.options().cull_back_faces = false;
            const DebugImages debug_both = renderer.renderDebug(scene, kSize, kSize);
            EXPECT_EQ(largestDifference(debug_both.relative_position, debug_front.relative_position), 0.0);
            EXPECT_EQ(largestDifference(debug_both.polygon, debug_front.polygon), 0.0) << toString(c.mesh.shape);
        }
}

TEST_F(GlPerfBehaviour, NeighbourKeysAreOneEditAwayAndDistinct) {
    const gl::VariantKey key{.model = LightingModel::BlinnPhong, .attenuation = true, .directional_lights = 1,
                             .point_lights = 2};
    const std::vector<gl::VariantKey> neighbours = gl::neighbourKeys(key, false);
    std::set<std::uint64_t> bits;
    for (const gl::VariantKey& k : neighbours) {
        EXPECT_NE(k.bits(), key.bits()) << k.describe();
        EXPECT_TRUE(bits.insert(k.bits()).second) << "twice: " << k.describe();
    }
    auto has = [&](gl::VariantKey k) { return bits.contains(k.bits()); };
    gl::VariantKey other_model = key;
    other_model.model = nextModel(key.model);  // the model B steps to
    gl::VariantKey gouraud = key;
    gouraud.shading = ShadingModel::Gouraud;
    gl::VariantKey one_more = key;
    one_more.point_lights = 3;
    gl::VariantKey one_fewer = key;
    one_fewer.directional_lights = 0;
    gl::VariantKey generic = key;
    generic.generic = true;
    EXPECT_TRUE(has(other_model));
    EXPECT_TRUE(has(gouraud));
    EXPECT_TRUE(has(one_more));
    EXPECT_TRUE(has(one_fewer));
    EXPECT_TRUE(has(generic));
    // A Phong-shaded scene whose back faces are culled: its flat and Gouraud neighbours light one side.
    const std::vector<gl::VariantKey> culled = gl::neighbourKeys(key, true);
    const auto flat = std::find_if(culled.begin(), culled.end(),
                                   [](const gl::VariantKey& k) { return k.shading == ShadingModel::Flat; });
    ASSERT_NE(flat, culled.end());
    EXPECT_TRUE(flat->one_sided);
    EXPECT_TRUE(std::none_of(culled.begin(), culled.end(), [](const gl::VariantKey& k) {
        return k.shading == ShadingModel::Phong && k.one_sided;
    }));
    // Never past the light limit.
    const gl::VariantKey full{.point_lights = gl_interface::kMaxLights};
    for (const gl::VariantKey& k : gl::neighbourKeys(full, false))
        EXPECT_LE(k.directional_lights + k.point_lights + k.spot_lights, gl_interface::kMaxLights) << k.describe();
}

TEST_F(GlPerfBehaviour, PrecompileBuildsTheNeighboursSoAnEditCompilesNothing) {
    Renderer renderer;
    const Scene scene = litSphere();
    const Viewport window{0, 0, GlContext::kDefaultBufferSize, GlContext::kDefaultBufferSize};
    renderer.draw(scene, window);
    const std::uint64_t after_first_draw = renderer.stats().programs_compiled;

    const PrecompileStats one = renderer.precompile(scene, 1);
    EXPECT_EQ(one.compiled, 1);
    EXPECT_GT(one.remaining, 5);
    EXPECT_EQ(renderer.stats().programs_compiled, after_first_draw + 1);

    // The warm-up draws are scissored to nothing: the framebuffer keeps every pixel.
    std::vector<float> before(4 * GlContext::kDefaultBufferSize * GlContext::kDefaultBufferSize);
    std::vector<float> after(before.size());
    glReadPixels(0, 0, window.width, window.height, GL_RGBA, GL_FLOAT, before.data());
    const PrecompileStats rest = renderer.precompile(scene, 1000);
    glReadPixels(0, 0, window.width, window.height, GL_RGBA, GL_FLOAT, after.data());
    EXPECT_EQ(before, after);
    EXPECT_EQ(rest.compiled, one.remaining);
    EXPECT_EQ(rest.remaining, 0);
    EXPECT_EQ(renderer.precompile(scene, 1000).compiled, 0) << "everything was built";

    // One edit away: the next lighting model (B), another shading model, a light more or fewer, k_s = 0.
    const std::uint64_t compiles = renderer.stats().programs_compiled;
    std::vector<Scene> edits(6, scene);
    edits[0].model = nextModel(scene.model);
    edits[1].shading = ShadingModel::Gouraud;
    edits[2].shading = ShadingModel::Flat;
    edits[3].lights.push_back(pointLight({-2.0, 1.0, 2.0}, {0.3, 0.3, 0.3}));
    edits[4].lights.pop_back();
    edits[5].objects[0].material.specular = {0.0, 0.0, 0.0};
    for (const Scene& edit : edits) renderer.draw(edit, window);
    renderer.options().specialize = false;
    renderer.draw(scene, window);
    EXPECT_EQ(renderer.stats().programs_compiled, compiles) << "an edit one step away compiled a program";
    EXPECT_THROW(renderer.precompile(scene, -1), std::invalid_argument);
}

TEST_F(GlPerfBehaviour, RenderOffscreenDrawsWhatRenderImageReads) {
    Renderer renderer;
    const Scene scene = litSphere();
    renderer.renderOffscreen(scene, kSize, kSize);
    const std::uint64_t compiles = renderer.stats().programs_compiled;
    EXPECT_EQ(compiles, 1u);
    const Image image = renderer.renderImage(scene, kSize, kSize);
    EXPECT_EQ(renderer.stats().programs_compiled, compiles);
    EXPECT_GT(coveredPixels(image), 0u);
    EXPECT_THROW(renderer.renderOffscreen(scene, 0, kSize), std::invalid_argument);
}

}  // namespace
}  // namespace shadelab
