#include "shadelab/scene.h"

#include "name_table.h"

namespace shadelab {

Scene defaultScene() {
    Scene scene;
    scene.name = "Default scene";
    scene.objects.front().material.ambient = {0.24725, 0.1995, 0.0745};  // classic "gold" (see materials.cpp)
    scene.objects.front().material.diffuse = {0.75164, 0.60648, 0.22648};
    scene.objects.front().material.specular = {0.628281, 0.555802, 0.366065};
    scene.objects.front().material.shininess = 51.2;
    scene.ambient_light = {0.3, 0.3, 0.3};

    Light key;
    key.type = LightType::Point;
    key.position = {3.0, 3.0, 4.0};
    key.color = {1.0, 1.0, 1.0};
    scene.lights.push_back(key);

    Light fill;
    fill.type = LightType::Directional;
    fill.direction = {1.0, 0.2, -0.5};
    fill.color = {0.25, 0.25, 0.3};
    scene.lights.push_back(fill);
    return scene;
}

namespace {
using detail::NameTable;
using detail::nameOf;
using detail::valueOf;

constexpr NameTable<ShadingModel, 3> kShadingNames{{
    {ShadingModel::Flat, "flat"}, {ShadingModel::Gouraud, "gouraud"}, {ShadingModel::Phong, "phong"}}};
constexpr NameTable<SpecularApprox, 3> kApproxNames{{{SpecularApprox::Pow, "pow"},
                                                     {SpecularApprox::Schlick, "schlick"},
                                                     {SpecularApprox::SphericalGaussian, "spherical-gaussian"}}};
constexpr NameTable<LightType, 3> kLightNames{{
    {LightType::Directional, "directional"}, {LightType::Point, "point"}, {LightType::Spot, "spot"}}};
constexpr NameTable<MeshShape, 6> kShapeNames{{{MeshShape::Sphere, "sphere"},
                                               {MeshShape::Icosphere, "icosphere"},
                                               {MeshShape::Cube, "cube"},
                                               {MeshShape::Torus, "torus"},
                                               {MeshShape::Plane, "plane"},
                                               {MeshShape::Obj, "obj"}}};
constexpr NameTable<Convention, 3> kConventionNames{{{Convention::Lecture, "lecture"},
                                                    {Convention::OpenGL, "opengl"},
                                                    {Convention::LearnOpenGL, "learnopengl"}}};

}  // namespace

const char* toString(ShadingModel v) { return nameOf(kShadingNames, v); }
const char* toString(SpecularApprox v) { return nameOf(kApproxNames, v); }
const char* toString(LightType v) { return nameOf(kLightNames, v); }
const char* toString(MeshShape v) { return nameOf(kShapeNames, v); }
const char* toString(Convention v) { return nameOf(kConventionNames, v); }
bool parse(const std::string& n, ShadingModel& out) { return valueOf(kShadingNames, n, out); }
bool parse(const std::string& n, SpecularApprox& out) { return valueOf(kApproxNames, n, out); }
bool parse(const std::string& n, LightType& out) { return valueOf(kLightNames, n, out); }
bool parse(const std::string& n, MeshShape& out) { return valueOf(kShapeNames, n, out); }
bool parse(const std::string& n, Convention& out) { return valueOf(kConventionNames, n, out); }

}  // namespace shadelab
