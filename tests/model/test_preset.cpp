// Presets: validation messages, defaults, warnings, OBJ resolution, exact round trips and atomic saving.
#include "shadelab/preset.h"

#include "shadelab/mesh.h"
#include "shadelab/validity.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path badPresetDir() { return fs::path(SHADELAB_TEST_DATA_DIR) / "presets" / "bad"; }
fs::path examplesDir() { return fs::path(SHADELAB_EXAMPLES_DIR); }

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void writeBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

// The PresetError message of loading `path`, or "" when it loads.
std::string loadError(const fs::path& path) {
    try {
        loadPreset(path);
    } catch (const PresetError& error) {
        return error.what();
    }
    return {};
}

std::string parseError(const std::string& text, const fs::path& base_dir = {}) {
    try {
        parsePreset(text, base_dir);
    } catch (const PresetError& error) {
        return error.what();
    }
    return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh, empty directory under the system temp folder, removed again by the destructor.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag) {
        path_ = fs::temp_directory_path() / ("shadelab-preset-test-" + tag + "-" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
        fs::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const fs::path& path() const { return path_; }

    // Names in the directory that look like savePreset's temporary files.
    std::vector<std::string> temporaryFiles() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(path_)) {
            const std::string name = entry.path().filename().string();
            if (contains(name, ".tmp-")) names.push_back(name);
        }
        return names;
    }

private:
    fs::path path_;
};

// ---------------------------------------------------------------------------------------------------
// Malformed files: each one refused with its own message, which names the field path and the value.

struct BadPreset {
    std::string file;
    std::string expected;  // substring of the message (after the "<file>: " prefix)
};

std::vector<BadPreset> badPresets() {
    const std::string missing_obj = (badPresetDir() / "models" / "no-such-model.obj").lexically_normal().string();
    const std::string bad_dir = (badPresetDir() / ".").lexically_normal().string();
    return {
        {"syntax-trailing-comma.json", "invalid JSON: parse error at line 4, column 1: syntax error while parsing object key"},
        {"syntax-unterminated-string.json", "invalid JSON: parse error at line 4, column 0: syntax error while parsing value - invalid string: control character U+000A (LF)"},
        {"empty-file.json", "invalid JSON: the file is empty (a preset is a JSON object)"},
        {"number-overflow.json", "invalid JSON at line 3, column 21: number overflow parsing '1e999'"},
        {"top-level-array.json", "(top level): expected a JSON object, got [1, 2]"},
        {"version-missing.json", "shadelab: missing; a preset starts with \"shadelab\": 1"},
        {"version-3.json", "shadelab: unsupported schema version 3 (this build reads versions 1 and 2)"},
        {"version-string.json", "shadelab: expected the schema version 1 or 2, got \"1\""},
        {"version-float.json", "shadelab: the schema version must be written as an integer (1 or 2), got 1 written as a floating-point number (such as 1.0 or 1e0)"},
        {"duplicate-key.json", "material.diffuse: given twice"},
        {"name-number.json", "name: expected a string, got 42"},
        {"shading-smooth.json", "shading: expected \"flat\", \"gouraud\" or \"phong\", got \"smooth\""},
        {"model-unknown.json", "model: expected \"phong\", \"blinn-phong\""},  // ..., then every other key
        {"material-string.json", "material: expected an object, got \"gold\""},
        {"shininess-negative.json", "material.shininess: must be ≥ 0, got -3"},
        {"shininess-string.json", "material.shininess: expected a number, got \"high\""},
        {"diffuse-two-components.json", "material.diffuse: expected an array of 3 numbers, got [1, 0]"},
        {"ambient-string-component.json", "material.ambient: expected an array of 3 numbers, got [0.1, \"0.2\", 0.3]"},
        {"specular-negative.json", "material.specular: colour components must be ≥ 0, got [0.5, -0.1, 0.5]"},
        {"background-null.json", "background: expected an array of 3 numbers, got null"},
        {"lights-object.json", "lights: expected an array of lights, got {\"type\": \"point\"}"},
        {"light-string.json", "lights[0]: expected an object, got \"point\""},
        {"light-type-missing.json", "lights[0].type: missing; expected \"directional\", \"point\" or \"spot\""},
        {"light-type-area.json", "lights[0].type: expected \"directional\", \"point\" or \"spot\", got \"area\""},
        {"attenuation-zero.json", "lights[1].attenuation: a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]"},
        {"attenuation-inverse-square-only.json", "lights[0].attenuation: a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 1] (A(0) = a = 0"},
        {"attenuation-constant-too-small.json", "lights[0].attenuation: the constant a must be ≥ 1e-9 (the GPU divides by A(d) in float, where 1/a would overflow or a would round to 0), got [1e-30, 0, 0]"},
        {"attenuation-negative.json", "lights[0].attenuation: coefficients [a, b, c] must be ≥ 0, got [1, -0.5, 0]"},
        {"attenuation-four-numbers.json", "lights[0].attenuation: expected an array of 3 numbers, got [1, 0, 0, 0]"},
        {"point-without-position.json", "lights[0].position: missing; a point light needs it"},
        {"spot-without-direction.json", "lights[0].direction: missing; a spot light needs it"},
        {"directional-zero-direction.json", "lights[0].direction: must be a non-zero vector (length ≥ 1e-9), got [0, 0, 0]"},
        {"light-color-negative.json", "lights[0].color: colour components must be ≥ 0, got [1, 1, -2]"},
        {"light-enabled-number.json", "lights[0].enabled: expected true or false, got 1"},
        {"spot-cutoff-120.json", "lights[0].cutoff_deg: must be in (0, 90], got 120"},
        {"spot-cutoff-zero.json", "lights[0].cutoff_deg: must be in (0, 90], got 0"},
        {"spot-soft-edge-over-cutoff.json", "lights[0].soft_edge_deg: must be in [0, cutoff_deg = 20], got 30"},
        {"spot-exponent-negative.json", "lights[0].exponent: must be ≥ 0, got -1"},
        {"position-too-far.json", "lights[0].position: components must be within ±1e9 (the GPU works in float), got [2e+09, 0, 0]"},
        {"mesh-empty.json", "mesh: expected \"shape\" (\"sphere\", \"icosphere\", \"cube\", \"torus\", \"plane\" or \"obj\") or \"obj\" (a file path), got {}"},
        {"mesh-shape-teapot.json", "mesh.shape: expected \"sphere\", \"icosphere\", \"cube\", \"torus\", \"plane\" or \"obj\", got \"teapot\""},
        {"mesh-shape-obj-without-path.json", "mesh.obj: missing; shape \"obj\" needs the path of the OBJ file"},
        {"mesh-obj-empty-path.json", "mesh.obj: expected a path to an OBJ file, got \"\""},
        {"mesh-obj-missing-file.json", "mesh.obj: file not found: " + missing_obj + " (from \"models/no-such-model.obj\")"},
        {"mesh-obj-is-directory.json", "mesh.obj: not a regular file: " + bad_dir + " (from \".\")"},
        {"sphere-detail-2.json", "mesh.detail: must be an integer in 3..512 for a sphere, got 2"},
        {"icosphere-detail-8.json", "mesh.detail: must be an integer in 0..7 for an icosphere, got 8"},
        {"detail-fraction.json", "mesh.detail: expected an integer, got 12.5"},
        {"detail-huge.json", "mesh.detail: must be an integer in 1..256 for a cube, got 18446744073709551615"},
        {"scale-zero-component.json", "transform.scale: every component must be non-zero (|s| ≥ 1e-9; a zero scale flattens the mesh and leaves its normals undefined), got [1, 0, 0.5]"},
        {"rotate-string.json", "transform.rotate_deg: expected an array of 3 numbers, got \"45\""},
        {"camera-eye-equals-target.json", "camera.target: must differ from eye (the view direction target - eye would be zero), got eye = [1, 2, 3], target = [1, 2, 3]"},
        {"camera-up-parallel.json", "camera.up: must not be parallel to the view direction target - eye = [0, -5, 0], got [0, 1, 0]"},
        {"camera-up-zero.json", "camera.up: must be a non-zero vector (length ≥ 1e-9), got [0, 0, 0]"},
        {"camera-fov-180.json", "camera.fov_deg: must be in (0, 180) degrees (vertical field of view), got 180"},
        {"camera-near-zero.json", "camera.near: must be > 0, got 0"},
        {"camera-far-before-near.json", "camera.far: far = 0.25 must be > near = 0.5"},
        {"camera-aspect-zero.json", "camera.aspect: must be > 0 (width / height of the view the scene was composed for), got 0"},
        {"camera-aspect-string.json", "camera.aspect: expected a number, got \"16:9\""},
        {"options-specular-fast.json", "options.specular: expected \"pow\", \"schlick\" or \"spherical-gaussian\", got \"fast\""},
        {"options-term-string.json", "options.terms.specular: expected true or false, got \"yes\""},
        {"output-srgb-string.json", "output.srgb: expected true or false, got \"true\""},
        {"options-convention-unknown.json", "options.convention: expected \"lecture\", \"opengl\" or \"learnopengl\", got \"unity\""},
        {"options-local-viewer-string.json", "options.local_viewer: expected true or false, got \"off\""},
        {"light-ambient-negative.json", "lights[0].ambient: colour components must be ≥ 0, got [0.1, -0.2, 0.1]"},
        {"light-ambient-two-components.json", "lights[0].ambient: expected an array of 3 numbers, got [0.2, 0.2]"},
    };
}

// gtest prints a failing parameter with this (instead of its bytes).
void PrintTo(const BadPreset& bad, std::ostream* out) { *out << bad.file; }

class MalformedPreset : public testing::TestWithParam<BadPreset> {};

TEST_P(MalformedPreset, IsRefusedWithItsOwnMessage) {
    const fs::path path = badPresetDir() / GetParam().file;
    ASSERT_TRUE(fs::is_regular_file(path)) << path;
    const std::string message = loadError(path);
    ASSERT_FALSE(message.empty()) << path << " was accepted";
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << "the message must start with the file name: " << message;
    EXPECT_TRUE(contains(message, GetParam().expected)) << "message:  " << message << "\nexpected: " << GetParam().expected;
}

std::string badPresetName(const testing::TestParamInfo<BadPreset>& info) {
    std::string name = fs::path(info.param.file).stem().string();
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(BadFiles, MalformedPreset, testing::ValuesIn(badPresets()), badPresetName);

TEST(MalformedPresetTable, CoversEveryBadFileWithDistinctMessages) {
    std::set<std::string> listed;
    std::set<std::string> messages;
    for (const BadPreset& bad : badPresets()) {
        EXPECT_TRUE(listed.insert(bad.file).second) << bad.file << " is listed twice";
        EXPECT_TRUE(messages.insert(bad.expected).second) << "two files expect the same message: " << bad.expected;
    }
    std::set<std::string> on_disk;
    for (const auto& entry : fs::directory_iterator(badPresetDir())) {
        if (entry.path().extension() == ".json") on_disk.insert(entry.path().filename().string());
    }
    EXPECT_EQ(listed, on_disk) << "every file in tests/data/presets/bad/ needs its expected message";
    EXPECT_GE(listed.size(), 25u);
}

TEST(PresetLoad, MissingFileAndDirectoryAreRefusedNamingThePath) {
    const fs::path missing = badPresetDir() / "does-not-exist.json";
    EXPECT_EQ(loadError(missing), missing.string() + ": cannot read preset: file not found");
    EXPECT_EQ(loadError(badPresetDir()), badPresetDir().string() + ": cannot read preset: it is a directory");
}

TEST(PresetLoad, SourceNamePrefixesParseMessages) {
    try {
        parsePreset(R"({"shadelab": 1, "shading": "smooth"})", {}, "inline text");
        FAIL() << "accepted";
    } catch (const PresetError& error) {
        EXPECT_STREQ(error.what(), "inline text: shading: expected \"flat\", \"gouraud\" or \"phong\", got \"smooth\"");
    }
}

TEST(PresetLoad, LongValuesAreShortenedInMessages) {
    std::string many = "[";
    for (int i = 0; i < 1000; ++i) many += (i ? ", " : "") + std::to_string(i);
    many += "]";
    const std::string message = parseError(R"({"shadelab": 1, "background": )" + many + "}");
    EXPECT_TRUE(contains(message, "background: expected an array of 3 numbers, got [0, 1, 2, 3")) << message;
    EXPECT_TRUE(contains(message, "…")) << message;
    EXPECT_LT(message.size(), 200u) << message;
}

TEST(PresetLoad, DeeplyNestedValueIsRefusedWithoutCrashing) {
    const std::string nested = std::string(100000, '[') + std::string(100000, ']');
    const std::string message = parseError(R"({"shadelab": 1, "background": )" + nested + "}");
    EXPECT_TRUE(contains(message, "background: expected an array of 3 numbers, got [[[[")) << message.substr(0, 200);
}

TEST(AttenuationValidation, AcceptsPositiveConstantAndNamesTheProblemOtherwise) {
    EXPECT_EQ(validateAttenuation({1.0, 0.0, 0.0}), "");
    EXPECT_EQ(validateAttenuation({1.0, 0.09, 0.032}), "");
    EXPECT_EQ(validateAttenuation({1e-3, 0.0, 1.0}), "");
    EXPECT_EQ(validateAttenuation({kMinAttenuationConstant, 1e9, 1e9}), "");
    EXPECT_EQ(validateAttenuation({1e-10, 0.0, 1.0}),
              "the constant a must be ≥ 1e-9 (the GPU divides by A(d) in float, where 1/a would overflow or a "
              "would round to 0), got [1e-10, 0, 1]");
    EXPECT_TRUE(contains(validateAttenuation({4.9e-324, 0.0, 0.0}), "the constant a must be ≥ 1e-9"));
    EXPECT_EQ(validateAttenuation({0.0, 0.0, 0.0}), "a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]");
    EXPECT_TRUE(contains(validateAttenuation({0.0, 1.0, 0.0}), "must stay > 0 for d ≥ 0, got [0, 1, 0] (A(0) = a = 0"));
    EXPECT_EQ(validateAttenuation({1.0, 0.0, -0.25}), "coefficients [a, b, c] must be ≥ 0, got [1, 0, -0.25]");
    EXPECT_EQ(validateAttenuation({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}),
              "coefficients must be finite, got [nan, 0, 0]");
    EXPECT_EQ(validateAttenuation({1.0, std::numeric_limits<double>::infinity(), 0.0}),
              "coefficients must be finite, got [1, inf, 0]");
}

// ---------------------------------------------------------------------------------------------------
// Defaults and warnings.

TEST(PresetDefaults, MinimalPresetIsTheDefaultSceneDescription) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1})");
    EXPECT_TRUE(loaded.scene == Scene{});
    EXPECT_TRUE(loaded.warnings.empty());
    EXPECT_TRUE(loaded.resolved_obj.empty());
}

TEST(PresetDefaults, OmittedMembersKeepTheirDefaultsNextToGivenOnes) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1,
        "material": {"shininess": 5},
        "lights": [{"type": "point", "position": [1, 2, 3]},
                   {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0]}],
        "camera": {"fov_deg": 60},
        "options": {"terms": {"ambient": false}}})");
    const Scene& scene = loaded.scene;
    const Material default_material;
    EXPECT_EQ(scene.objects[0].material.shininess, 5.0);
    EXPECT_EQ(scene.objects[0].material.ambient, default_material.ambient);
    EXPECT_EQ(scene.objects[0].material.diffuse, default_material.diffuse);
    EXPECT_EQ(scene.objects[0].material.specular, default_material.specular);

    ASSERT_EQ(scene.lights.size(), 2u);
    Light expected_point;
    expected_point.type = LightType::Point;
    expected_point.position = {1.0, 2.0, 3.0};
    EXPECT_TRUE(scene.lights[0] == expected_point);
    Light expected_spot;
    expected_spot.type = LightType::Spot;
    expected_spot.position = {0.0, 3.0, 0.0};
    expected_spot.direction = {0.0, -1.0, 0.0};
    EXPECT_TRUE(scene.lights[1] == expected_spot);
    EXPECT_EQ(scene.lights[1].cutoff_deg, Light{}.cutoff_deg);

    EXPECT_EQ(scene.camera.fov_deg, 60.0);
    EXPECT_EQ(scene.camera.eye, Camera{}.eye);
    EXPECT_FALSE(scene.options.terms.ambient);
    EXPECT_TRUE(scene.options.terms.diffuse);
    EXPECT_TRUE(scene.options.terms.specular);
    EXPECT_TRUE(loaded.warnings.empty());
}

TEST(PresetDefaults, IcosphereWithoutDetailGetsAValidLevel) {
    const Scene scene = parsePreset(R"({"shadelab": 1, "mesh": {"shape": "icosphere"}})").scene;
    EXPECT_EQ(scene.objects[0].mesh.shape, MeshShape::Icosphere);
    EXPECT_EQ(scene.objects[0].mesh.detail, 4);
    EXPECT_EQ(parsePreset(R"({"shadelab": 1, "mesh": {"shape": "torus"}})").scene.objects[0].mesh.detail, MeshDesc{}.detail);
}

TEST(PresetWarnings, UnknownKeysAreReportedWithTheirPathAndIgnored) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1, "colour": [1, 0, 0],
        "material": {"shinines": 12, "glossiness": 3},
        "lights": [{"type": "point", "position": [1, 2, 3], "radius": 2}],
        "options": {"terms": {"emission": true}}})");
    // Nested objects report when they are finished, so the top-level key comes last. "colour" gets no
    // suggestion: "color" is a key of a light, not of the top level.
    const std::vector<std::string> expected{
        "material.shinines: unknown key (ignored); did you mean \"shininess\"?",
        "material.glossiness: unknown key (ignored)",
        "lights[0].radius: unknown key (ignored)",
        "options.terms.emission: unknown key (ignored)",
        "colour: unknown key (ignored)",
    };
    EXPECT_EQ(loaded.warnings, expected);
    EXPECT_EQ(loaded.scene.objects[0].material.shininess, Material{}.shininess);  // the misspelt key did nothing
}

TEST(PresetWarnings, AHugeUnknownKeyIsShortenedInItsWarning) {
    const std::string key(100000, 'k');
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1, ")" + key + R"(": 0})");
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], std::string(64, 'k') + "…: unknown key (ignored)");
}

TEST(PresetWarnings, FieldsAnotherLightTypeUsesAreKeptWithoutWarning) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1, "lights": [
        {"type": "point", "position": [1, 2, 3], "cutoff_deg": 40, "direction": [0, 0, -1]}]})");
    EXPECT_TRUE(loaded.warnings.empty());
    ASSERT_EQ(loaded.scene.lights.size(), 1u);
    EXPECT_EQ(loaded.scene.lights[0].cutoff_deg, 40.0);
    EXPECT_EQ(loaded.scene.lights[0].direction, Vec3(0.0, 0.0, -1.0));
    // ...and still validated.
    EXPECT_TRUE(contains(parseError(R"({"shadelab": 1, "lights": [{"type": "point", "position": [1, 2, 3], "cutoff_deg": 95}]})"),
                         "lights[0].cutoff_deg: must be in (0, 90], got 95"));
}

// ---------------------------------------------------------------------------------------------------
// The conventions switch: options.convention, options.local_viewer, lights[i].ambient.

TEST(PresetConventions, NamesRoundTripAndUnknownOnesAreRejected) {
    const std::vector<std::pair<Convention, std::string>> names{
        {Convention::Lecture, "lecture"}, {Convention::OpenGL, "opengl"}, {Convention::LearnOpenGL, "learnopengl"}};
    for (const auto& [convention, name] : names) {
        EXPECT_EQ(toString(convention), name);
        Convention parsed = Convention::Lecture;
        ASSERT_TRUE(parse(name, parsed)) << name;
        EXPECT_EQ(parsed, convention);
    }
    Convention kept = Convention::OpenGL;
    EXPECT_FALSE(parse("LearnOpenGL", kept));  // names are lower case, as every preset name
    EXPECT_EQ(kept, Convention::OpenGL);
}

TEST(PresetConventions, DefaultsAreTheLectureWithALocalViewerAndNoLightAmbient) {
    const Scene scene =
        parsePreset(R"({"shadelab": 1, "lights": [{"type": "point", "position": [1, 2, 3]}]})").scene;
    EXPECT_EQ(scene.options.convention, Convention::Lecture);
    EXPECT_TRUE(scene.options.local_viewer);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].ambient, Vec3(0.0));
}

TEST(PresetCamera, TheComposedAspectIsReadAndRoundTripsAndIsWrittenOnlyWhenSet) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1, "camera": {"fov_deg": 30, "aspect": 1.7778}})");
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    ASSERT_TRUE(loaded.scene.camera.aspect.has_value());
    EXPECT_EQ(*loaded.scene.camera.aspect, 1.7778);
    const std::string text = presetToJson(loaded.scene);
    EXPECT_EQ(nlohmann::json::parse(text)["camera"]["aspect"], 1.7778);
    const LoadedPreset again = parsePreset(text);
    EXPECT_TRUE(again.scene == loaded.scene);
    EXPECT_EQ(presetToJson(again.scene), text);
    // Without it the camera has none, and none is written.
    const LoadedPreset plain = parsePreset(R"({"shadelab": 1})");
    EXPECT_FALSE(plain.scene.camera.aspect.has_value());
    EXPECT_FALSE(nlohmann::json::parse(presetToJson(plain.scene))["camera"].contains("aspect"));
}

TEST(PresetConventions, FieldsAreReadAndRoundTripExactly) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1,
        "lights": [{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "ambient": [0.1, 0.2, 0.30000000000000004]},
                   {"type": "directional", "direction": [1, -1, 0]}],
        "options": {"convention": "opengl", "local_viewer": false}})");
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    const Scene& scene = loaded.scene;
    EXPECT_EQ(scene.options.convention, Convention::OpenGL);
    EXPECT_FALSE(scene.options.local_viewer);
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].ambient, Vec3(0.1, 0.2, 0.30000000000000004));
    EXPECT_EQ(scene.lights[1].ambient, Vec3(0.0));

    const std::string text = presetToJson(scene);
    const nlohmann::json saved = nlohmann::json::parse(text);
    EXPECT_EQ(saved["options"]["convention"], "opengl");
    EXPECT_EQ(saved["options"]["local_viewer"], false);
    EXPECT_EQ(saved["lights"][0]["ambient"], nlohmann::json::parse("[0.1, 0.2, 0.30000000000000004]"));
    // Under "opengl" the field is written even at its default, so the file shows what can be edited.
    EXPECT_EQ(saved["lights"][1]["ambient"], nlohmann::json::parse("[0.0, 0.0, 0.0]"));
    const LoadedPreset again = parsePreset(text);
    EXPECT_TRUE(again.scene == scene);
    EXPECT_EQ(presetToJson(again.scene), text);
}

TEST(PresetConventions, EveryConventionRoundTripsAndLightAmbientIsWrittenOnlyWhereItMatters) {
    for (const Convention convention : {Convention::Lecture, Convention::OpenGL, Convention::LearnOpenGL}) {
        Scene scene;
        scene.options.convention = convention;
        scene.options.local_viewer = convention != Convention::OpenGL;
        Light plain;  // ambient left at 0
        Light with_ambient;
        with_ambient.ambient = {0.25, 0.5, 0.125};
        scene.lights = {plain, with_ambient};
        const std::string text = presetToJson(scene);
        const nlohmann::json saved = nlohmann::json::parse(text);
        const std::string label = toString(convention);
        EXPECT_EQ(saved["options"]["convention"], label);
        EXPECT_EQ(saved["options"]["local_viewer"], scene.options.local_viewer) << label;
        EXPECT_EQ(saved["lights"][0].contains("ambient"), convention == Convention::OpenGL) << label;
        // A non-zero value is kept under every convention, so switching back does not lose it.
        EXPECT_EQ(saved["lights"][1]["ambient"], nlohmann::json::parse("[0.25, 0.5, 0.125]")) << label;
        const LoadedPreset again = parsePreset(text);
        EXPECT_TRUE(again.scene == scene) << label;
        EXPECT_TRUE(again.warnings.empty()) << label;
    }
}

// ---------------------------------------------------------------------------------------------------
// OBJ paths.

TEST(PresetObj, RelativePathResolvesAgainstThePresetsFolder) {
    ScratchDir scratch("relative-obj");
    fs::create_directories(scratch.path() / "scenes");
    fs::create_directories(scratch.path() / "models");
    writeBytes(scratch.path() / "models" / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeBytes(scratch.path() / "scenes" / "tri.json", R"({"shadelab": 1, "mesh": {"obj": "../models/tri.obj"}})");

    const LoadedPreset loaded = loadPreset(scratch.path() / "scenes" / "tri.json");
    EXPECT_EQ(loaded.scene.objects[0].mesh.shape, MeshShape::Obj);
    EXPECT_EQ(loaded.scene.objects[0].mesh.obj_path, "../models/tri.obj");  // kept as written, so saving keeps it
    EXPECT_TRUE(loaded.resolved_obj.is_absolute());
    EXPECT_EQ(loaded.resolved_obj, (scratch.path() / "models" / "tri.obj").lexically_normal());

    // parsePreset resolves against the base folder it is given.
    const LoadedPreset parsed = parsePreset(R"({"shadelab": 1, "mesh": {"obj": "models/tri.obj"}})", scratch.path());
    EXPECT_EQ(parsed.resolved_obj, (scratch.path() / "models" / "tri.obj").lexically_normal());
    // The same text from another folder does not find the file, and says where it looked.
    EXPECT_TRUE(contains(parseError(R"({"shadelab": 1, "mesh": {"obj": "models/tri.obj"}})", scratch.path() / "scenes"),
                         "mesh.obj: file not found: " + (scratch.path() / "scenes" / "models" / "tri.obj").string()));
}

TEST(PresetObj, AbsolutePathIsUsedAsIs) {
    const fs::path model = examplesDir() / "models" / "trefoil-knot.obj";
    const LoadedPreset loaded =
        parsePreset(nlohmann::json{{"shadelab", 1}, {"mesh", {{"obj", model.string()}}}}.dump(), "/nonexistent");
    EXPECT_EQ(loaded.resolved_obj, model.lexically_normal());
    EXPECT_EQ(loaded.scene.objects[0].mesh.obj_path, model.string());
}

TEST(PresetObj, BuiltInShapeKeepsAnObjPathWithoutNeedingTheFile) {
    const LoadedPreset loaded = parsePreset(R"({"shadelab": 1, "mesh": {"shape": "cube", "detail": 2, "obj": "gone.obj"}})");
    EXPECT_EQ(loaded.scene.objects[0].mesh.shape, MeshShape::Cube);
    EXPECT_EQ(loaded.scene.objects[0].mesh.obj_path, "gone.obj");
    EXPECT_TRUE(loaded.resolved_obj.empty());
    EXPECT_TRUE(loaded.warnings.empty());
}

// ---------------------------------------------------------------------------------------------------
// Examples.

std::vector<std::string> exampleFiles() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(examplesDir())) {
        if (entry.path().extension() == ".json") names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Every value of `original` appears, equal, at the same place in `saved` (numbers compared as doubles).
void expectValuesKept(const nlohmann::json& original, const nlohmann::json& saved, const std::string& path) {
    if (original.is_object()) {
        ASSERT_TRUE(saved.is_object()) << path;
        for (const auto& [key, value] : original.items()) {
            ASSERT_TRUE(saved.contains(key)) << path << "." << key << " was not written";
            expectValuesKept(value, saved[key], path + "." + key);
        }
    } else if (original.is_array()) {
        ASSERT_TRUE(saved.is_array()) << path;
        ASSERT_EQ(original.size(), saved.size()) << path;
        for (std::size_t i = 0; i < original.size(); ++i) {
            expectValuesKept(original[i], saved[i], path + "[" + std::to_string(i) + "]");
        }
    } else if (original.is_number()) {
        ASSERT_TRUE(saved.is_number()) << path;
        EXPECT_EQ(original.get<double>(), saved.get<double>()) << path;
    } else {
        EXPECT_EQ(original, saved) << path;
    }
}

class ExamplePreset : public testing::TestWithParam<std::string> {};

TEST_P(ExamplePreset, LoadsWithoutWarnings) {
    const LoadedPreset loaded = loadPreset(examplesDir() / GetParam());
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    EXPECT_FALSE(loaded.scene.name.empty());
}

TEST_P(ExamplePreset, RoundTripsExactly) {
    const fs::path path = examplesDir() / GetParam();
    const LoadedPreset loaded = loadPreset(path);
    const std::string saved = presetToJson(loaded.scene);

    // save(load(x)) keeps every value x gave...
    expectValuesKept(nlohmann::json::parse(readBytes(path)), nlohmann::json::parse(saved), GetParam());
    // ...load(save(scene)) == scene, and saving again gives the same text.
    const LoadedPreset again = parsePreset(saved, path.parent_path());
    EXPECT_TRUE(again.scene == loaded.scene);
    EXPECT_EQ(again.resolved_obj, loaded.resolved_obj);
    EXPECT_TRUE(again.warnings.empty());
    EXPECT_EQ(presetToJson(again.scene), saved);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExamplePreset, testing::ValuesIn(exampleFiles()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string name = fs::path(info.param).stem().string();
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(Examples, IncludeTheScenesTheIssueAsksFor) {
    const std::vector<std::string> files = exampleFiles();
    for (const char* required : {"gold-sphere.json", "red-plastic.json", "spot-on-plane.json",
                                 "coarse-sphere-gouraud.json", "coarse-sphere-phong.json", "obj-nonuniform-scale.json"}) {
        EXPECT_NE(std::find(files.begin(), files.end(), required), files.end()) << required;
    }
}

TEST(Examples, DefaultSceneFileDescribesTheBuiltInDefaultScene) {
    EXPECT_TRUE(loadPreset(examplesDir() / "default-scene.json").scene == defaultScene());
}

TEST(Examples, ClassicMaterialValuesAreThePublishedOnes) {
    const Material gold = loadPreset(examplesDir() / "gold-sphere.json").scene.objects[0].material;
    EXPECT_EQ(gold.ambient, Vec3(0.24725, 0.1995, 0.0745));
    EXPECT_EQ(gold.diffuse, Vec3(0.75164, 0.60648, 0.22648));
    EXPECT_EQ(gold.specular, Vec3(0.628281, 0.555802, 0.366065));
    EXPECT_EQ(gold.shininess, 51.2);
    const Material red = loadPreset(examplesDir() / "red-plastic.json").scene.objects[0].material;
    EXPECT_EQ(red.ambient, Vec3(0.0, 0.0, 0.0));
    EXPECT_EQ(red.diffuse, Vec3(0.5, 0.0, 0.0));
    EXPECT_EQ(red.specular, Vec3(0.7, 0.6, 0.6));
    EXPECT_EQ(red.shininess, 32.0);
}

TEST(Examples, CoarseSpherePairDiffersOnlyInShading) {
    Scene gouraud = loadPreset(examplesDir() / "coarse-sphere-gouraud.json").scene;
    const Scene phong = loadPreset(examplesDir() / "coarse-sphere-phong.json").scene;
    EXPECT_EQ(gouraud.shading, ShadingModel::Gouraud);
    EXPECT_EQ(phong.shading, ShadingModel::Phong);
    EXPECT_EQ(gouraud.objects[0].mesh.shape, MeshShape::Sphere);
    EXPECT_EQ(gouraud.objects[0].mesh.detail, 8);  // 8 stacks x 16 slices
    EXPECT_GE(gouraud.objects[0].material.shininess, 100.0);
    gouraud.shading = phong.shading;
    gouraud.name = phong.name;
    EXPECT_TRUE(gouraud == phong);
}

TEST(Examples, ObjExampleUsesANonUniformScaleAndAGeneratedModelWithoutNormals) {
    const LoadedPreset loaded = loadPreset(examplesDir() / "obj-nonuniform-scale.json");
    EXPECT_EQ(loaded.scene.objects[0].mesh.shape, MeshShape::Obj);
    const Vec3 s = loaded.scene.objects[0].transform.scale;
    EXPECT_TRUE(s.x != s.y && s.y != s.z && s.x != s.z) << "scale must be non-uniform";
    EXPECT_EQ(loaded.resolved_obj, (examplesDir() / "models" / "trefoil-knot.obj").lexically_normal());
    const std::string obj = readBytes(loaded.resolved_obj);
    EXPECT_TRUE(contains(obj, "\nv ")) << "no vertices";
    EXPECT_TRUE(contains(obj, "\nf ")) << "no faces";
    EXPECT_FALSE(contains(obj, "\nvn ")) << "the model should make the loader compute normals";
    EXPECT_TRUE(fs::is_regular_file(examplesDir() / "models" / "make_trefoil_knot.py"));
}

TEST(Examples, TheFullExampleInTheDocsIsWhatSavingWrites) {
    const std::string docs = readBytes(examplesDir().parent_path() / "docs" / "presets.md");
    const std::string fence = "```json\n";
    const std::size_t start = docs.find(fence);
    ASSERT_NE(start, std::string::npos) << "docs/presets.md has no JSON example";
    const std::size_t end = docs.find("```", start + fence.size());
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(docs.substr(start + fence.size(), end - start - fence.size()),
              presetToJson(loadPreset(examplesDir() / "spot-on-plane.json").scene));
}

// ---------------------------------------------------------------------------------------------------
// Exact round trips of generated scenes.

// Random finite doubles drawn from their bit patterns (so every exponent and long mantissas appear),
// kept to the preset's ±1e9 range.
class RandomDoubles {
public:
    explicit RandomDoubles(std::uint64_t seed) : engine_(seed) {}
    double any() {  // in [-1e9, 1e9]
        while (true) {
            const double x = std::bit_cast<double>(engine_());
            if (std::isfinite(x) && std::abs(x) <= 1e9) return x;
        }
    }
    double nonNegative() { return std::abs(any()); }
    // An attenuation constant validation accepts: [kMinAttenuationConstant, 1e9].
    double attenuationConstant() {
        while (true) {
            const double x = nonNegative();
            if (x >= kMinAttenuationConstant) return x;
        }
    }
    double in(double lo, double hi) {  // uniform in [lo, hi], with full-length mantissas
        return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(engine_);
    }
    Vec3 vec3() { return {any(), any(), any()}; }
    Vec3 colour() { return {nonNegative(), nonNegative(), nonNegative()}; }
    bool coin() { return (engine_() & 1u) != 0; }
    std::uint64_t bits() { return engine_(); }

private:
    std::mt19937_64 engine_;
};

Scene randomScene(RandomDoubles& r, int index) {
    Scene scene;
    scene.name = "random scene " + std::to_string(index) + " \"quoted\" \\ ünïcode";
    scene.shading = static_cast<ShadingModel>(r.bits() % 3);
    scene.model = static_cast<LightingModel>(r.bits() % 2);
    scene.objects[0].material = {r.colour(), r.colour(), r.colour(), r.nonNegative(), r.in(kMinRoughness, kMaxRoughness), {}, {}};
    scene.ambient_light = r.colour();
    const int light_count = static_cast<int>(r.bits() % 9);
    for (int i = 0; i < light_count; ++i) {
        Light light;
        light.type = static_cast<LightType>(r.bits() % 3);
        light.enabled = r.coin();
        // Fields the type does not use are sometimes left at their defaults, sometimes not.
        if (light.type != LightType::Directional || r.coin()) light.position = r.vec3();
        if (light.type != LightType::Point || r.coin()) {
            do light.direction = r.vec3();
            while (std::sqrt(light.direction.x * light.direction.x + light.direction.y * light.direction.y +
                             light.direction.z * light.direction.z) < 1e-9);
        }
        light.color = r.colour();
        if (light.type != LightType::Directional || r.coin()) {
            light.attenuation = {r.attenuationConstant(), r.nonNegative(), r.nonNegative()};
        }
        if (light.type == LightType::Spot || r.coin()) {
            light.cutoff_deg = r.in(1e-6, 90.0);
            light.exponent = r.nonNegative();
            light.soft_edge_deg = r.in(0.0, light.cutoff_deg);
        }
        if (r.coin()) light.ambient = r.colour();  // kept under every convention
        scene.lights.push_back(light);
    }
    scene.objects[0].mesh.shape = static_cast<MeshShape>(r.bits() % 5);  // built-in shapes (OBJ: own test)
    const DetailRange range = detailRange(scene.objects[0].mesh.shape);
    scene.objects[0].mesh.detail = range.min + static_cast<int>(r.bits() % static_cast<std::uint64_t>(range.max - range.min + 1));
    if (r.coin()) scene.objects[0].mesh.obj_path = "left/over.obj";
    scene.objects[0].transform.translate = r.vec3();
    scene.objects[0].transform.rotate_deg = r.vec3();
    for (int i = 0; i < 3; ++i) scene.objects[0].transform.scale[i] = (r.coin() ? 1.0 : -1.0) * r.in(1e-3, 1e3);
    scene.camera.eye = {r.in(-100, 100), r.in(-100, 100), r.in(-100, 100)};
    scene.camera.target = scene.camera.eye + Vec3(r.in(1, 10), r.in(-10, 10), r.in(-10, 10));
    scene.camera.up = {r.in(-1, 1), r.in(-1, 1), r.in(5, 10)};  // never parallel to the view (x-major)
    scene.camera.fov_deg = r.in(1e-3, 179.0);
    scene.camera.near = r.in(1e-6, 10.0);
    scene.camera.far = scene.camera.near + r.in(1e-3, 1e6);
    scene.background = r.colour();
    scene.options.energy_normalized = r.coin();
    scene.options.specular_approx = static_cast<SpecularApprox>(r.bits() % 3);
    scene.options.terms = {r.coin(), r.coin(), r.coin()};
    scene.options.convention = static_cast<Convention>(r.bits() % 3);
    scene.options.local_viewer = r.coin();
    scene.srgb_output = r.coin();
    return scene;
}

TEST(PresetRoundTrip, RandomScenesReloadEqualAndSaveIdentically) {
    RandomDoubles random(20240611);
    for (int i = 0; i < 300; ++i) {
        const Scene scene = randomScene(random, i);
        const std::string text = presetToJson(scene);
        LoadedPreset loaded;
        ASSERT_NO_THROW(loaded = parsePreset(text)) << text;
        ASSERT_TRUE(loaded.scene == scene) << "scene " << i << " changed on the way:\n" << text;
        EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
        ASSERT_EQ(presetToJson(loaded.scene), text) << "scene " << i;
    }
}

TEST(PresetRoundTrip, EveryDoubleComesBackBitForBit) {
    // One scene carrying 8 lights x 14 doubles, refilled 200 times: about 22 000 values, compared as bits.
    RandomDoubles random(7);
    for (int round = 0; round < 200; ++round) {
        Scene scene;
        for (int i = 0; i < 8; ++i) {
            Light light;
            light.type = LightType::Spot;
            light.position = random.vec3();
            light.direction = random.vec3();
            const Vec3& d = light.direction;
            if (std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) < 1e-9) light.direction = {1.0, 0.0, 0.0};
            light.color = random.colour();
            light.attenuation = {random.attenuationConstant(), random.nonNegative(), random.nonNegative()};
            light.cutoff_deg = random.in(0.5, 90.0);
            light.exponent = random.nonNegative();
            light.soft_edge_deg = random.in(0.0, light.cutoff_deg);
            scene.lights.push_back(light);
        }
        const Scene loaded = parsePreset(presetToJson(scene)).scene;
        ASSERT_EQ(loaded.lights.size(), scene.lights.size());
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& a = scene.lights[i];
            const Light& b = loaded.lights[i];
            const double originals[] = {a.position.x, a.position.y, a.position.z, a.direction.x, a.direction.y,
                                        a.direction.z, a.color.x, a.color.y, a.color.z, a.attenuation.constant,
                                        a.attenuation.linear, a.attenuation.quadratic, a.cutoff_deg, a.exponent};
            const double reloaded[] = {b.position.x, b.position.y, b.position.z, b.direction.x, b.direction.y,
                                       b.direction.z, b.color.x, b.color.y, b.color.z, b.attenuation.constant,
                                       b.attenuation.linear, b.attenuation.quadratic, b.cutoff_deg, b.exponent};
            for (std::size_t k = 0; k < std::size(originals); ++k) {
                ASSERT_EQ(std::bit_cast<std::uint64_t>(originals[k]), std::bit_cast<std::uint64_t>(reloaded[k]))
                    << "light " << i << " value " << k << ": " << originals[k];
            }
        }
    }
}

TEST(PresetRoundTrip, ObjMeshAndItsDetailRoundTrip) {
    Scene scene;
    scene.objects[0].mesh.shape = MeshShape::Obj;
    scene.objects[0].mesh.obj_path = "models/trefoil-knot.obj";
    scene.objects[0].mesh.detail = 5;  // kept for when the explorer switches back to a built-in shape
    const LoadedPreset loaded = parsePreset(presetToJson(scene), examplesDir());
    EXPECT_TRUE(loaded.scene == scene);
    EXPECT_EQ(loaded.resolved_obj, (examplesDir() / "models" / "trefoil-knot.obj").lexically_normal());
}

TEST(PresetWriter, WritesShortestExactNumbersAndCompactVectors) {
    Scene scene;
    scene.objects[0].material.diffuse = {0.1, 1.0 / 3.0, 51.2};
    const std::string text = presetToJson(scene);
    EXPECT_TRUE(contains(text, "\"diffuse\": [0.1, 0.3333333333333333, 51.2]")) << text;
    EXPECT_TRUE(contains(text, "\"shadelab\": 1,")) << text;
    EXPECT_EQ(text.back(), '\n');
}

TEST(PresetWriter, RefusesANameThatIsNotUtf8) {
    Scene scene;
    scene.name = "bad \xff byte";
    EXPECT_THROW(presetToJson(scene), PresetError);
}

// ---------------------------------------------------------------------------------------------------
// Atomic saving.

TEST(PresetSave, ReplacesTheFileKeepsItsModeAndLeavesNoTemporaryFile) {
    ScratchDir scratch("save");
    const fs::path path = scratch.path() / "scene.json";
    writeBytes(path, "old contents");
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);

    const Scene scene = defaultScene();
    savePreset(scene, path);
    EXPECT_EQ(readBytes(path), presetToJson(scene));
    EXPECT_TRUE(loadPreset(path).scene == scene);
    struct stat info {};
    ASSERT_EQ(::stat(path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0640u);
    EXPECT_TRUE(scratch.temporaryFiles().empty());
}

TEST(PresetSave, FollowsASymlinkToItsTarget) {
    ScratchDir scratch("symlink");
    const fs::path target = scratch.path() / "real.json";
    const fs::path link = scratch.path() / "link.json";
    writeBytes(target, "old");
    fs::create_symlink(target, link);
    savePreset(defaultScene(), link);
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(readBytes(target), presetToJson(defaultScene()));
}

TEST(PresetSave, OntoADirectoryFailsNamingThePathAndLeavesItIntact) {
    ScratchDir scratch("onto-dir");
    const fs::path path = scratch.path() / "taken";
    fs::create_directories(path);
    writeBytes(path / "inside.txt", "keep me");
    try {
        savePreset(defaultScene(), path);
        FAIL() << "saving onto a directory succeeded";
    } catch (const PresetError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind("cannot save preset " + path.string() + ": ", 0), 0u) << message;
        EXPECT_TRUE(contains(message, "Is a directory")) << message;
    }
    EXPECT_TRUE(fs::is_directory(path));
    EXPECT_EQ(readBytes(path / "inside.txt"), "keep me");
    EXPECT_TRUE(scratch.temporaryFiles().empty());
}

TEST(PresetSave, FailureToCreateTheTemporaryFileKeepsTheOldFileByteIdentical) {
    // A name that fits the file system's 255-byte limit while "<name>.tmp-XXXXXX" does not: the save
    // fails before the old file could be touched, even for root (who ignores permission bits).
    ScratchDir scratch("long-name");
    const fs::path path = scratch.path() / (std::string(250, 'p') + ".json");
    const std::string old_bytes = presetToJson(parsePreset(R"({"shadelab": 1, "name": "old"})").scene);
    writeBytes(path, old_bytes);
    try {
        savePreset(defaultScene(), path);
        FAIL() << "the save succeeded";
    } catch (const PresetError& error) {
        EXPECT_TRUE(contains(error.what(), "cannot save preset " + path.string() + ": cannot create a file in"))
            << error.what();
        EXPECT_TRUE(contains(error.what(), "File name too long")) << error.what();
    }
    EXPECT_EQ(readBytes(path), old_bytes);
    EXPECT_TRUE(scratch.temporaryFiles().empty());
}

TEST(PresetSave, IntoAReadOnlyDirectoryKeepsTheOldFileByteIdentical) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories; see the long-name test";
    ScratchDir scratch("read-only");
    const fs::path path = scratch.path() / "scene.json";
    const std::string old_bytes = "{\"shadelab\": 1}\n";
    writeBytes(path, old_bytes);
    fs::permissions(scratch.path(), fs::perms::owner_read | fs::perms::owner_exec);
    try {
        savePreset(defaultScene(), path);
        FAIL() << "the save succeeded";
    } catch (const PresetError& error) {
        EXPECT_TRUE(contains(error.what(), "cannot save preset " + path.string())) << error.what();
        EXPECT_TRUE(contains(error.what(), "Permission denied")) << error.what();
    }
    fs::permissions(scratch.path(), fs::perms::owner_all);
    EXPECT_EQ(readBytes(path), old_bytes);
    EXPECT_TRUE(scratch.temporaryFiles().empty());
}

TEST(PresetSave, IntoAMissingFolderFailsNamingThePath) {
    ScratchDir scratch("missing-folder");
    const fs::path path = scratch.path() / "no" / "such" / "scene.json";
    try {
        savePreset(defaultScene(), path);
        FAIL() << "the save succeeded";
    } catch (const PresetError& error) {
        EXPECT_TRUE(contains(error.what(), "cannot save preset " + path.string())) << error.what();
        EXPECT_TRUE(contains(error.what(), "No such file or directory")) << error.what();
    }
}

TEST(PresetSave, RefusesAnInvalidSceneAndKeepsTheOldFile) {
    ScratchDir scratch("invalid-scene");
    const fs::path path = scratch.path() / "scene.json";
    writeBytes(path, "previous");
    Scene scene = defaultScene();
    scene.lights[0].attenuation = {0.0, 0.0, 0.0};
    try {
        savePreset(scene, path);
        FAIL() << "an invalid scene was saved";
    } catch (const PresetError& error) {
        EXPECT_TRUE(contains(error.what(), "the scene is invalid"));
        EXPECT_TRUE(contains(error.what(), "lights[0].attenuation: a + b·d + c·d² must stay > 0 for d ≥ 0, got [0, 0, 0]"))
            << error.what();
    }
    EXPECT_EQ(readBytes(path), "previous");
    EXPECT_TRUE(scratch.temporaryFiles().empty());
}

}  // namespace
}  // namespace shadelab
