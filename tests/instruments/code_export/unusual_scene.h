// unusual_scene.h — a scene whose values are hard to write as source code: a name with quotes,
// backslashes, control characters, digits after an escape and UTF-8; numbers that need all 17
// significant digits, tiny and huge magnitudes, negative zero; every enum away from its default; no
// light of each kind left out. Shared by the code-export generator (which exports it at build time)
// and test_code_export.cpp (which compares the compiled export with it).
#pragma once

#include "shadelab/scene.h"

#include <string>
#include <vector>

namespace shadelab::test {

inline Scene unusualScene() {
    Scene s;
    s.name = "Quote \" backslash \\ tab\t newline\n bell\a then 7 digits \x01" "234 and UTF-8: αβ·²";
    s.shading = ShadingModel::Gouraud;
    s.model = LightingModel::Phong;
    s.objects[0].material = Material{{1.0 / 3.0, 0.1, 2.0 / 3.0}, {0.1 + 0.2, 1e-300, 123456789.125}, {-0.0, 5e-324, 1e9}, 1e-7, 0.5, {}, {}};
    s.ambient_light = {0.30000000000000004, 0.0, 1.0};
    Light directional;
    directional.type = LightType::Directional;
    directional.direction = {1e-9, -1.0, 0.5};
    directional.color = {0.2, 0.2, 0.25};
    directional.enabled = false;
    Light point;
    point.type = LightType::Point;
    point.position = {3.0, -2.5, 1e6};
    point.attenuation = {1.0, 0.09, 0.032};
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0, 3.0, 0.5};
    spot.direction = {0.15, -1.0, -0.2};
    spot.color = {1.0, 0.95, 0.8};
    spot.attenuation = {0.001, 0.0, 1.0};
    spot.cutoff_deg = 25.5;
    spot.exponent = 8.25;
    spot.soft_edge_deg = 4.0;
    s.lights = {directional, point, spot};
    s.objects[0].mesh = MeshDesc{MeshShape::Obj, 17, "models/knot \"quoted\".obj"};
    s.objects[0].transform = Transform{{0.1, 0.2, 0.3}, {10.0, -20.0, 370.0}, {2.0, 0.5, -1.0}};
    s.camera = Camera{{0.0, 4.0, 6.0}, {0.0, 0.1, 0.0}, {0.0, 1.0, 0.0}, 33.3, 0.05, 250.0, 1.25};
    s.background = {0.05, 0.05, 0.08};
    s.options = Options{true, SpecularApprox::SphericalGaussian, Terms{true, false, true}};
    s.srgb_output = true;
    return s;
}

// Three scenes that between them hold every value of every enum the export writes as an enumerator
// (shading, lighting model, specular approximation, light type, mesh shape, a map's wrap and filter),
// so the compile test builds each enumerator's spelling.
inline std::vector<Scene> everyEnumScenes() {
    const ShadingModel shadings[] = {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong};
    const LightingModel models[] = {LightingModel::Phong, LightingModel::BlinnPhong, LightingModel::Phong};
    const SpecularApprox approxes[] = {SpecularApprox::Pow, SpecularApprox::Schlick, SpecularApprox::SphericalGaussian};
    const MeshShape shapes[] = {MeshShape::Sphere, MeshShape::Icosphere, MeshShape::Cube,
                                MeshShape::Torus,  MeshShape::Plane,     MeshShape::Obj};
    const Wrap wraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror};
    const Filter filters[] = {Filter::Nearest, Filter::Linear, Filter::Trilinear};
    std::vector<Scene> scenes;
    for (int i = 0; i < 3; ++i) {
        Scene s = unusualScene();
        s.name = "every value " + std::to_string(i + 1);
        s.shading = shadings[i];
        s.model = models[i];
        s.options.specular_approx = approxes[i];
        s.objects.resize(2);
        for (int k = 0; k < 2; ++k) {
            Object& object = s.objects[static_cast<std::size_t>(k)];
            object.name = "shape " + std::to_string(2 * i + k);
            object.mesh = MeshDesc{shapes[2 * i + k], 8, shapes[2 * i + k] == MeshShape::Obj ? "models/any.obj" : ""};
            object.material.diffuse_map = TextureMap{"textures/a.png", {1.0, 1.0}, {0.0, 0.0}, wraps[i], filters[(i + k) % 3]};
        }
        scenes.push_back(s);
    }
    return scenes;
}

}  // namespace shadelab::test
