// Tests of "copy as GLSL" and "copy as C++" (code_export.h).
//
// The C++ export is checked by compiling it: at build time shadelab_code_export_generator writes
// exportCpp() of an awkward scene and of several example presets into exported_scenes.cpp, which is
// compiled into this test; the test compares each compiled scene with the one it came from. The
// GLSL export is parsed back here, number by number, and compared exactly with the scene.
#include "code_export/unusual_scene.h"

#include "shadelab/code_export.h"
#include "shadelab/materials.h"
#include "shadelab/preset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::test {
// Defined in the generated exported_scenes.cpp.
std::vector<std::pair<std::string, Scene>> exportedScenes();
}  // namespace shadelab::test

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path examplesDir() { return fs::path(SHADELAB_EXAMPLES_DIR); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// ---------------------------------------------------------------- numbers

TEST(CodeExportNumber, RoundTripsExactlyAndIsAFloatLiteral) {
    const std::vector<double> values{0.24725,   51.2,    1.0,     -1.0,     0.0,    -0.0,     1.0 / 3.0,
                                     0.1 + 0.2, 1e-300,  5e-324,  1e22,     1e9,    -123.456, 2.0 / 3.0,
                                     1e-7,      0.00001, 65536.0, 0.000007, 3250.0, std::numeric_limits<double>::max()};
    for (double value : values) {
        const std::string text = exportNumber(value);
        EXPECT_NE(text.find_first_of(".e"), std::string::npos) << text;  // never an int literal
        EXPECT_TRUE(sameBits(std::strtod(text.c_str(), nullptr), value)) << text;
    }
    EXPECT_EQ(exportNumber(1.0), "1.0");
    EXPECT_EQ(exportNumber(0.24725), "0.24725");
    EXPECT_EQ(exportNumber(-0.0), "-0.0");
    EXPECT_EQ(exportNumber(1e-7), "1e-07");
}

TEST(CodeExportNumber, RefusesNonFiniteNamingTheField) {
    try {
        exportNumber(std::nan(""), "lights[1].color");
        FAIL() << "no exception";
    } catch (const CodeExportError& e) {
        EXPECT_STREQ(e.what(), "lights[1].color: nan is not a finite number, so it has no literal");
    }
    EXPECT_THROW(exportNumber(INFINITY), CodeExportError);
}

// ---------------------------------------------------------------- C++ (compiled)

TEST(CodeExportCpp, CompiledSnippetsReproduceTheirScenes) {
    const auto scenes = test::exportedScenes();
    ASSERT_GE(scenes.size(), 8u);
    for (const auto& [label, compiled] : scenes) {
        Scene original;
        if (label == "unusual") original = test::unusualScene();
        else if (label.starts_with("every value ")) original = test::everyEnumScenes().at(std::stoul(label.substr(12)) - 1);
        else original = loadPreset(examplesDir() / label).scene;
        EXPECT_TRUE(compiled == original) << label;
        // == on doubles treats -0.0 and 0.0 alike; the literals must keep even the sign.
        EXPECT_TRUE(sameBits(compiled.objects[0].material.specular.x, original.objects[0].material.specular.x)) << label;
        EXPECT_EQ(compiled.name, original.name) << label;
    }
}

TEST(CodeExportCpp, NamesTheVariableAndRefusesBadOnes) {
    const std::string text = exportCpp(defaultScene(), "gold");
    EXPECT_NE(text.find("shadelab::Scene gold{"), std::string::npos) << text;
    EXPECT_NE(text.find(".shininess = 51.2,"), std::string::npos);
    EXPECT_NE(text.find(".specular_map = std::nullopt},"), std::string::npos) << text;
    for (const char* bad : {"", "2scenes", "my scene", "a-b"}) EXPECT_THROW(exportCpp(defaultScene(), bad), CodeExportError) << bad;
    Scene broken = defaultScene();
    broken.lights[1].color.y = NAN;
    try {
        exportCpp(broken);
        FAIL() << "no exception";
    } catch (const CodeExportError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("lights[1].color: ", 0), 0u) << e.what();
    }
}

// ---------------------------------------------------------------- GLSL (parsed back)

// The numbers after '=' on the first line that `declaration` matches at its start, up to the ';', read
// with strtod. An array constructor's size ("vec3[24](" holds the 24) is skipped. `what` names the
// declaration in the failure when no line matches.
std::vector<double> numbersDeclared(const std::string& glsl, const std::regex& declaration, const std::string& what) {
    std::istringstream lines(glsl);
    const std::regex number("(^|[(, ])(-?[0-9][0-9.e+-]*)");
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, declaration)) continue;
        std::string rest = line.substr(static_cast<std::size_t>(m.length(0)));
        rest = rest.substr(0, rest.find(';'));
        if (const std::size_t constructor = rest.find("]("); constructor != std::string::npos) rest = rest.substr(constructor);
        std::vector<double> values;
        for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number); it != std::sregex_iterator(); ++it)
            values.push_back(std::strtod((*it)[2].str().c_str(), nullptr));
        return values;
    }
    ADD_FAILURE() << "no " << what << " in\n" << glsl;
    return {};
}

// The numbers of the uniform `name` ("uniform <type> <name>[N] = ...").
std::vector<double> declaredNumbers(const std::string& glsl, const std::string& name) {
    return numbersDeclared(glsl, std::regex("^uniform [a-z0-9]+ " + name + "(\\[[0-9]+\\])? = "), "declaration of " + name);
}

std::string declaredText(const std::string& glsl, const std::string& name) {
    std::istringstream lines(glsl);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("uniform ", 0) == 0 && line.find(" " + name) != std::string::npos)
            return line.substr(line.find('=') + 2, line.find(';') - line.find('=') - 2);
    return "(missing)";
}

void expectVec3s(const std::vector<double>& parsed, const std::vector<Vec3>& expected, const std::string& what) {
    ASSERT_EQ(parsed.size(), 3 * expected.size()) << what;
    for (std::size_t i = 0; i < expected.size(); ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_TRUE(sameBits(parsed[3 * i + c], expected[i][c])) << what << "[" << i << "] channel " << c;
}

void expectGlslHoldsEveryValue(const Scene& s, const std::string& label) {
    const std::string glsl = exportGlsl(s);
    for (unsigned char c : glsl) ASSERT_LT(c, 0x80) << label << ": GLSL source must be ASCII";
    expectVec3s(declaredNumbers(glsl, "u_ka"), {s.objects[0].material.ambient}, label + " u_ka");
    expectVec3s(declaredNumbers(glsl, "u_kd"), {s.objects[0].material.diffuse}, label + " u_kd");
    expectVec3s(declaredNumbers(glsl, "u_ks"), {s.objects[0].material.specular}, label + " u_ks");
    expectVec3s(declaredNumbers(glsl, "u_ambient_light"), {s.ambient_light}, label + " u_ambient_light");
    const auto shininess = declaredNumbers(glsl, "u_shininess");
    ASSERT_EQ(shininess.size(), 1u);
    EXPECT_TRUE(sameBits(shininess[0], s.objects[0].material.shininess)) << label;
    EXPECT_EQ(declaredText(glsl, "u_lighting_model"),
              s.model == LightingModel::Phong ? "SHADELAB_PHONG" : "SHADELAB_BLINN_PHONG")
        << label;
    EXPECT_EQ(declaredText(glsl, "u_energy_normalized"), s.options.energy_normalized ? "true" : "false") << label;

    std::vector<Vec3> positions, directions, colors, attenuations;
    std::vector<double> cutoffs, exponents, soft_edges, types;
    std::string enabled;
    for (const Light& l : s.lights) {
        positions.push_back(l.position);
        directions.push_back(l.direction);
        colors.push_back(l.color);
        attenuations.push_back({l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic});
        cutoffs.push_back(l.cutoff_deg);
        exponents.push_back(l.exponent);
        soft_edges.push_back(l.soft_edge_deg);
        types.push_back(l.type == LightType::Directional ? 0.0 : l.type == LightType::Point ? 1.0 : 2.0);
        enabled += (enabled.empty() ? "" : ", ") + std::string(l.enabled ? "true" : "false");
    }
    expectVec3s(declaredNumbers(glsl, "u_light_position"), positions, label + " positions");
    expectVec3s(declaredNumbers(glsl, "u_light_direction"), directions, label + " directions");
    expectVec3s(declaredNumbers(glsl, "u_light_color"), colors, label + " colours");
    expectVec3s(declaredNumbers(glsl, "u_light_attenuation"), attenuations, label + " attenuations");
    EXPECT_EQ(declaredNumbers(glsl, "u_light_cutoff_deg"), cutoffs) << label;
    EXPECT_EQ(declaredNumbers(glsl, "u_light_exponent"), exponents) << label;
    EXPECT_EQ(declaredNumbers(glsl, "u_light_soft_edge_deg"), soft_edges) << label;
    EXPECT_EQ(declaredNumbers(glsl, "u_light_type"), types) << label;
    const std::string n = std::to_string(s.lights.size());
    EXPECT_EQ(declaredText(glsl, "u_light_enabled"), "bool[" + n + "](" + enabled + ")") << label;
    EXPECT_NE(glsl.find("const int SHADELAB_LIGHT_COUNT = " + n + ";"), std::string::npos) << label;
}

TEST(CodeExportGlsl, HoldsEveryValueOfTheExamples) {
    for (const char* name : {"gold-sphere.json", "spot-on-plane.json", "attenuation-falloff.json", "red-plastic.json"})
        expectGlslHoldsEveryValue(loadPreset(examplesDir() / name).scene, name);
    expectGlslHoldsEveryValue(test::unusualScene(), "unusual");
}

TEST(CodeExportGlsl, TheUsualDeclarationForm) {
    const std::string glsl = exportGlsl(loadPreset(examplesDir() / "gold-sphere.json").scene);
    EXPECT_NE(glsl.find("uniform vec3 u_ka = vec3(0.24725, 0.1995, 0.0745);"), std::string::npos) << glsl;
    EXPECT_NE(glsl.find("uniform float u_shininess = 51.2;"), std::string::npos) << glsl;
    EXPECT_NE(glsl.find("uniform vec3 u_light_position[2] = vec3[2](vec3(3.0, 3.0, 4.0), "), std::string::npos) << glsl;
}

// The numbers of the constant array `name` ("const <type> <name>[N] = ...").
std::vector<double> constantNumbers(const std::string& glsl, const std::string& name) {
    return numbersDeclared(glsl, std::regex("^const [a-z0-9]+ " + name + "\\[[0-9]+\\] = "), "constant " + name);
}

TEST(CodeExportGlsl, TheMaterialChartExportsEveryObjectsMaterialNamed) {
    const Scene chart = loadPreset(examplesDir() / "material-chart.json").scene;
    ASSERT_EQ(chart.objects.size(), materialLibrary().size()) << "the material chart holds every material of the table";
    ASSERT_GE(chart.objects.size(), 24u);
    const std::string glsl = exportGlsl(chart);
    EXPECT_NE(glsl.find("const int SHADELAB_OBJECT_COUNT = " + std::to_string(chart.objects.size()) + ";"), std::string::npos)
        << glsl;
    std::vector<Vec3> ka, kd, ks;
    std::vector<double> shininess;
    for (std::size_t i = 0; i < chart.objects.size(); ++i) {
        const Object& o = chart.objects[i];
        ka.push_back(o.material.ambient);
        kd.push_back(o.material.diffuse);
        ks.push_back(o.material.specular);
        shininess.push_back(o.material.shininess);
        // Each entry is named: the object's name and the library material it is.
        std::string library = "custom";
        for (const NamedMaterial& entry : materialLibrary())
            if (entry.material == o.material) library = std::string(entry.name);
        EXPECT_NE(library, "custom") << o.name << ": the chart's spheres hold the table's materials";
        const std::string named = "// [" + std::to_string(i) + "] \"" + o.name + "\": " + library + "\n";
        EXPECT_NE(glsl.find(named), std::string::npos) << named;
    }
    expectVec3s(constantNumbers(glsl, "SHADELAB_OBJECT_KA"), ka, "k_a per object");
    expectVec3s(constantNumbers(glsl, "SHADELAB_OBJECT_KD"), kd, "k_d per object");
    expectVec3s(constantNumbers(glsl, "SHADELAB_OBJECT_KS"), ks, "k_s per object");
    const std::vector<double> parsed = constantNumbers(glsl, "SHADELAB_OBJECT_SHININESS");
    ASSERT_EQ(parsed.size(), shininess.size());
    for (std::size_t i = 0; i < parsed.size(); ++i) EXPECT_TRUE(sameBits(parsed[i], shininess[i])) << "shininess " << i;
    // Two different materials at least: the arrays are not one material repeated.
    EXPECT_NE(chart.objects[0].material, chart.objects[1].material);
}

TEST(CodeExportGlsl, OneObjectStillGetsItsArrayEntry) {
    const Scene s = defaultScene();
    const std::string glsl = exportGlsl(s);
    EXPECT_NE(glsl.find("const int SHADELAB_OBJECT_COUNT = 1;"), std::string::npos) << glsl;
    expectVec3s(constantNumbers(glsl, "SHADELAB_OBJECT_KD"), {s.objects[0].material.diffuse}, "k_d");
}

TEST(CodeExportGlsl, NoLightsLeavesTheArraysOut) {
    Scene s = defaultScene();
    s.lights.clear();
    const std::string glsl = exportGlsl(s);
    EXPECT_NE(glsl.find("const int SHADELAB_LIGHT_COUNT = 0;"), std::string::npos) << glsl;
    std::istringstream lines(glsl);
    for (std::string line; std::getline(lines, line);)
        EXPECT_FALSE(line.rfind("uniform ", 0) == 0 && line.find(" u_light_") != std::string::npos) << line;
}

TEST(CodeExportGlsl, NonAsciiNameBecomesQuestionMarks) {
    Scene s = defaultScene();
    s.name = "Kugel \xC3\xBC\nzwei";  // "ü" and a newline
    const std::string glsl = exportGlsl(s);
    EXPECT_EQ(glsl.rfind("// shadelab scene \"Kugel ???zwei\"\n", 0), 0u) << glsl;
}

TEST(CodeExportGlsl, RefusesNonFiniteNamingTheField) {
    Scene s = defaultScene();
    s.lights[0].attenuation.quadratic = INFINITY;
    try {
        exportGlsl(s);
        FAIL() << "no exception";
    } catch (const CodeExportError& e) {
        EXPECT_EQ(std::string(e.what()), "lights[0].attenuation: inf is not a finite number, so it has no literal");
    }
}

}  // namespace
}  // namespace shadelab
