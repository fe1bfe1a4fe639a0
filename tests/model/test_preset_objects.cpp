// Presets of several objects (schema version 2): reading, validation messages naming the object,
// "fit", the version kept on save, and version 1 files loading as one object and saving unchanged.
#include "shadelab/preset.h"

#include "shadelab/file_writer.h"
#include "shadelab/materials.h"
#include "shadelab/mesh.h"
#include "shadelab/mesh_fit.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

// The message parsePreset throws for `json`, or "" when it loads.
std::string errorOf(const std::string& json) {
    try {
        parsePreset(json);
    } catch (const PresetError& e) {
        return e.what();
    }
    return {};
}

std::string v2With(const std::string& objects) { return R"({"shadelab": 2, "objects": )" + objects + "}"; }

Scene threeObjects() {
    Scene scene = defaultScene();
    scene.name = "three";
    Object floor;
    floor.name = "floor";
    floor.mesh = {MeshShape::Plane, 4, {}};
    floor.material.diffuse = {0.3, 0.6, 0.2};
    floor.transform.translate = {0.0, -1.0, 0.0};
    floor.transform.scale = {4.0, 1.0, 4.0};
    Object cube;
    cube.name = "cube";
    cube.mesh = {MeshShape::Cube, 2, {}};
    cube.material.shininess = 7.5;
    cube.transform = {{1.5, 0.0, 0.25}, {10.0, 20.0, 30.0}, {0.5, 1.0, 2.0}};
    scene.objects.front().name = "gold sphere";
    scene.objects.push_back(floor);
    scene.objects.push_back(cube);
    return scene;
}

// The examples are hand-written; their saved form is the canonical version 1 text, which must then
// survive load and save byte for byte.
TEST(PresetObjects, EveryVersion1ExampleLoadsAsOneObjectAndSavesByteForByte) {
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(SHADELAB_EXAMPLES_DIR)) {
        if (entry.path().extension() != ".json") continue;
        const std::string text = readBytes(entry.path());
        if (text.find("\"shadelab\": 1") == std::string::npos) continue;
        const LoadedPreset loaded = loadPreset(entry.path());
        ASSERT_EQ(loaded.scene.objects.size(), 1u) << entry.path();
        EXPECT_TRUE(loaded.scene.objects.front().name.empty()) << entry.path();
        EXPECT_EQ(loaded.scene.origin.version, 1) << entry.path();
        const std::string canonical = presetToJson(loaded.scene);
        EXPECT_EQ(canonical.rfind("{\n  \"shadelab\": 1,", 0), 0u) << entry.path() << " saves as version 1";
        EXPECT_EQ(canonical.find("\"objects\""), std::string::npos) << entry.path();
        EXPECT_EQ(presetToJson(parsePreset(canonical, entry.path().parent_path()).scene), canonical)
            << entry.path() << " must save back byte for byte";
        ++checked;
    }
    EXPECT_GE(checked, 10);
}

TEST(PresetObjects, SeveralObjectsRoundTripAsVersion2) {
    const Scene scene = threeObjects();
    const std::string text = presetToJson(scene);
    EXPECT_NE(text.find("\"shadelab\": 2"), std::string::npos);
    EXPECT_NE(text.find("\"objects\": ["), std::string::npos);
    EXPECT_EQ(text.find("\"material\": {\n    \"ambient\""), std::string::npos) << "no top-level material in v2";
    const LoadedPreset loaded = parsePreset(text);
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    EXPECT_EQ(loaded.scene, scene);
    ASSERT_EQ(loaded.scene.objects.size(), 3u);
    EXPECT_EQ(loaded.scene.objects[1].name, "floor");
    EXPECT_EQ(loaded.scene.objects[2].transform.scale, Vec3(0.5, 1.0, 2.0));
    EXPECT_EQ(loaded.scene.objects[2].material.shininess, 7.5);
    EXPECT_EQ(presetToJson(loaded.scene), text);
}

TEST(PresetObjects, TheVersionReadIsTheVersionWritten) {
    // One object read from a version 2 file stays version 2 ...
    const LoadedPreset one = parsePreset(v2With(R"([{"mesh": {"shape": "cube"}}])"));
    EXPECT_EQ(one.scene.origin.version, 2);
    EXPECT_NE(presetToJson(one.scene).find("\"shadelab\": 2"), std::string::npos);
    // ... a version 1 scene given a second object, a name or fit becomes version 2 ...
    LoadedPreset v1 = parsePreset(presetToJson(defaultScene()));
    EXPECT_NE(presetToJson(v1.scene).find("\"shadelab\": 1"), std::string::npos);
    Scene named = v1.scene;
    named.objects.front().name = "ball";
    EXPECT_NE(presetToJson(named).find("\"shadelab\": 2"), std::string::npos);
    Scene two = v1.scene;
    two.objects.push_back(Object{});
    EXPECT_NE(presetToJson(two).find("\"shadelab\": 2"), std::string::npos);
    // ... and the origin is bookkeeping, not part of the value.
    EXPECT_EQ(one.scene.origin.version == v1.scene.origin.version, false);
    Scene a = defaultScene(), b = defaultScene();
    b.origin.version = 2;
    EXPECT_EQ(a, b);
}

TEST(PresetObjects, DefaultsOfAnObjectEntry) {
    const LoadedPreset loaded = parsePreset(v2With("[{}, {\"name\": \"b\"}]"));
    ASSERT_EQ(loaded.scene.objects.size(), 2u);
    EXPECT_EQ(loaded.scene.objects[0], Object{});
    EXPECT_EQ(loaded.scene.objects[1].name, "b");
    EXPECT_EQ(loaded.scene.objects[1].mesh, MeshDesc{});
}

TEST(PresetObjects, EveryNewFieldIsValidatedWithItsPath) {
    const std::string scale = errorOf(v2With(
        R"([{}, {}, {"transform": {"scale": [1, 0, 1]}}])"));
    EXPECT_NE(scale.find("objects[2].transform.scale: every component must be non-zero"), std::string::npos) << scale;
    EXPECT_NE(scale.find("got [1, 0, 1]"), std::string::npos) << scale;
    EXPECT_NE(errorOf(v2With(R"([{"material": {"shininess": -1}}])")).find("objects[0].material.shininess: must be ≥ 0"),
              std::string::npos);
    EXPECT_NE(errorOf(v2With(R"([{}, {"mesh": {"shape": "cone"}}])")).find("objects[1].mesh.shape: expected"),
              std::string::npos);
    EXPECT_NE(errorOf(v2With(R"([{"mesh": {"shape": "sphere", "fit": 1}}])")).find("objects[0].mesh.fit: expected true or false"),
              std::string::npos);
    EXPECT_NE(errorOf(v2With(R"([{"name": 3}])")).find("objects[0].name: expected a string, got 3"), std::string::npos);
    EXPECT_NE(errorOf(v2With("[3]")).find("objects[0]: expected an object, got 3"), std::string::npos);
    EXPECT_NE(errorOf(v2With("{}")).find("objects: expected an array of objects"), std::string::npos);
    EXPECT_NE(errorOf(v2With("[]")).find("objects: must hold 1..256 objects, got 0"), std::string::npos);
    std::string many = "[{}";
    for (int i = 1; i < 257; ++i) many += ", {}";
    many += "]";
    EXPECT_NE(errorOf(v2With(many)).find("objects: must hold 1..256 objects, got 257"), std::string::npos);
    EXPECT_EQ(errorOf(v2With(many.substr(0, many.size() - 5) + "]")), "") << "256 objects load";
    EXPECT_NE(errorOf(R"({"shadelab": 2})").find("objects: missing"), std::string::npos);
}

TEST(PresetObjects, UnknownKeysAreWarnedWithTheObjectsPath) {
    const LoadedPreset loaded = parsePreset(v2With(R"([{}, {"colour": [1, 0, 0]}])"));
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings.front().rfind("objects[1].colour: unknown key (ignored)", 0), 0u) << loaded.warnings.front();
    // "objects" is not a version 1 field.
    const LoadedPreset v1 = parsePreset(R"({"shadelab": 1, "mesh": {"shape": "cube"}, "objects": []})");
    ASSERT_EQ(v1.warnings.size(), 1u);
    EXPECT_NE(v1.warnings[0].find("objects: unknown key"), std::string::npos) << v1.warnings[0];
    // Version 2 has no top-level material, mesh or transform.
    const LoadedPreset v2 = parsePreset(R"({"shadelab": 2, "material": {}, "objects": [{}]})");
    ASSERT_EQ(v2.warnings.size(), 1u);
    EXPECT_NE(v2.warnings[0].find("material: unknown key"), std::string::npos);
}

TEST(PresetObjects, FitIsReadWrittenAndResolvedPerObject) {
    const fs::path dir = fs::temp_directory_path() / "shadelab_preset_objects";
    fs::create_directories(dir);
    writeFile(dir / "tri.obj", "v 100 0 0\nv 101 0 0\nv 100 1 0\nf 1 2 3\n");
    const std::string json = v2With(R"([{"mesh": {"shape": "cube"}}, {"name": "model", "mesh": {"obj": "tri.obj", "fit": true}}])");
    writeFile(dir / "two.json", json);
    const LoadedPreset loaded = loadPreset(dir / "two.json");
    ASSERT_EQ(loaded.resolved_objs.size(), 2u);
    EXPECT_TRUE(loaded.resolved_objs[0].empty()) << "a built-in shape has no file";
    EXPECT_EQ(loaded.resolved_objs[1], (dir / "tri.obj").lexically_normal());
    EXPECT_EQ(loaded.resolved_obj, loaded.resolved_objs[1]);
    EXPECT_TRUE(loaded.scene.objects[1].mesh.fit);
    EXPECT_NE(presetToJson(loaded.scene).find("\"fit\": true"), std::string::npos);
    // The fitted mesh lies in the unit sphere, centred.
    const MeshData fitted = buildObjectMesh(loaded.scene.objects[1].mesh, loaded.resolved_objs[1]);
    const BoundingSphere bounds = boundingSphere(fitted);
    EXPECT_NEAR(bounds.radius, 1.0, 1e-6);
    EXPECT_NEAR(glm::length(bounds.center), 0.0, 1e-6);
    const BoundingSphere raw = boundingSphere(buildMesh(loaded.scene.objects[1].mesh, loaded.resolved_objs[1]));
    EXPECT_NEAR(raw.center.x, 100.5, 1e-6) << "without fit the file's own coordinates";
    fs::remove_all(dir);
}

// "fit" is a mesh option in both versions: a version 1 file reads it, keeps it and stays version 1.
TEST(PresetObjects, VersionOneReadsFitAndSavesItAsVersionOne) {
    const std::string json = R"({"shadelab": 1, "mesh": {"obj": "bunny.obj", "fit": true}})";
    const fs::path dir = fs::temp_directory_path() / "shadelab_preset_v1_fit";
    fs::create_directories(dir);
    writeFile(dir / "bunny.obj", "v 100 0 0\nv 101 0 0\nv 100 1 0\nf 1 2 3\n");
    writeFile(dir / "bunny.json", json);
    const LoadedPreset loaded = loadPreset(dir / "bunny.json");
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    EXPECT_TRUE(loaded.scene.objects.front().mesh.fit);
    const std::string text = presetToJson(loaded.scene);
    EXPECT_NE(text.find("\"shadelab\": 1"), std::string::npos) << text;
    EXPECT_NE(text.find("\"fit\": true"), std::string::npos) << text;
    const LoadedPreset again = parsePreset(text, dir);
    EXPECT_EQ(again.scene, loaded.scene);
    EXPECT_EQ(presetToJson(again.scene), text) << "saved again: the same bytes";
    // A version 1 file without "fit" writes none.
    EXPECT_EQ(presetToJson(parsePreset(R"({"shadelab": 1})").scene).find("\"fit\""), std::string::npos);
    // The value is checked as in version 2.
    EXPECT_NE(errorOf(R"({"shadelab": 1, "mesh": {"shape": "cube", "fit": 1}})").find("mesh.fit: expected true or false"),
              std::string::npos);
    fs::remove_all(dir);
}

TEST(PresetObjects, SceneBoundsEncloseEveryObject) {
    const Scene scene = threeObjects();
    const BoundingSphere all = sceneBounds(scene);
    for (const Object& object : scene.objects) {
        const BoundingSphere one = objectBounds(object);
        EXPECT_LE(glm::length(one.center - all.center) + one.radius, all.radius * (1.0 + 1e-12));
    }
    Scene empty;
    empty.objects.clear();
    EXPECT_LT(sceneBounds(empty).radius, 0.0) << "no objects, no bounds";
}

TEST(PresetObjects, TheMaterialChartIsTheMaterialTableOneNamedSphereEach) {
    const LoadedPreset chart = loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / "material-chart.json");
    const auto table = materialLibrary();
    ASSERT_EQ(chart.scene.objects.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(chart.scene.objects[i].name, table[i].name);
        EXPECT_EQ(chart.scene.objects[i].material, table[i].material) << table[i].name;
        EXPECT_EQ(chart.scene.objects[i].mesh.shape, MeshShape::Sphere);
    }
    EXPECT_EQ(chart.scene.lights.size(), 1u) << "under one light";
}

TEST(PresetObjects, TheNewExamplesLoadWithoutWarnings) {
    for (const char* name : {"material-chart.json", "spot-floor-objects.json", "lab-floor-phong.json",
                             "lab-floor-blinn-phong.json"}) {
        const LoadedPreset loaded = loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / name);
        EXPECT_TRUE(loaded.warnings.empty()) << name << ": " << loaded.warnings.front();
        EXPECT_EQ(loaded.scene.origin.version, 2) << name;
    }
    // The lecture's lab floor: ambient 0.05, specular 0.3, exponents 8 (Phong) and 32 (Blinn-Phong).
    const Scene phong = loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / "lab-floor-phong.json").scene;
    const Scene blinn = loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / "lab-floor-blinn-phong.json").scene;
    EXPECT_EQ(phong.ambient_light, Vec3(0.05));
    EXPECT_EQ(phong.objects.front().material.specular, Vec3(0.3));
    EXPECT_EQ(phong.objects.front().material.shininess, 8.0);
    EXPECT_EQ(blinn.objects.front().material.shininess, 32.0);
    EXPECT_EQ(blinn.model, LightingModel::BlinnPhong);
}

}  // namespace
}  // namespace shadelab
