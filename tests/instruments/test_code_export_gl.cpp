// gl tier: "copy as GLSL" compiles as GLSL 4.10 on the headless backend, and every uniform's initialiser holds the
// scene's value (read back with glGetUniform*, which returns the initial value until the program sets
// one).
#include "shadelab/gl_objects.h"

#include "shadelab/code_export.h"
#include "gl_test.h"
#include "shadelab/preset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class CodeExportGl : public GlTest {};

// A fragment shader that uses every exported uniform, so none is optimised away.
std::string fragmentShader(const Scene& scene) {
    std::string main =
        "out vec4 colour;\n"
        "void main() {\n"
        "    vec3 sum = u_ka + u_kd + u_ks + u_ambient_light + vec3(u_shininess);\n"
        "    sum += vec3(float(u_lighting_model) + float(u_specular_approx) + float(u_energy_normalized) +\n"
        "                float(u_term_ambient) + float(u_term_diffuse) + float(u_term_specular));\n";
    if (!scene.lights.empty()) {
        main +=
            "    for (int i = 0; i < SHADELAB_LIGHT_COUNT; ++i) {\n"
            "        sum += u_light_position[i] + u_light_direction[i] + u_light_color[i] + u_light_attenuation[i];\n"
            "        sum += vec3(u_light_cutoff_deg[i] + u_light_exponent[i] + u_light_soft_edge_deg[i] +\n"
            "                    float(u_light_type[i]) + float(u_light_enabled[i]));\n"
            "    }\n";
    }
    // Every object's material: the constant arrays compile and are indexable.
    main +=
        "    for (int i = 0; i < SHADELAB_OBJECT_COUNT; ++i)\n"
        "        sum += SHADELAB_OBJECT_KA[i] + SHADELAB_OBJECT_KD[i] + SHADELAB_OBJECT_KS[i] + vec3(SHADELAB_OBJECT_SHININESS[i]);\n";
    main += "    colour = vec4(sum, 1.0);\n}\n";
    return "#version 410 core\n" + exportGlsl(scene) + main;
}

gl::Program compileExport(const Scene& scene) {
    const gl::Shader vertex = gl::Shader::compile(
        gl::ShaderStage::Vertex,
        {"#version 410 core\nin vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n", {"vertex"}, "export"});
    const gl::Shader fragment = gl::Shader::compile(gl::ShaderStage::Fragment, {fragmentShader(scene), {"export"}, "export"});
    return gl::Program::link(vertex, fragment, {}, "export");
}

void expectVec3Uniform(const gl::Program& program, const std::string& name, const Vec3& expected) {
    const GLint location = program.uniformLocation(name.c_str());
    ASSERT_GE(location, 0) << name;
    GLfloat value[3] = {0, 0, 0};
    glGetUniformfv(program.id(), location, value);
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(value[c], static_cast<float>(expected[c])) << name << " channel " << c;
}

void expectFloatUniform(const gl::Program& program, const std::string& name, double expected) {
    const GLint location = program.uniformLocation(name.c_str());
    ASSERT_GE(location, 0) << name;
    GLfloat value = 0;
    glGetUniformfv(program.id(), location, &value);
    EXPECT_FLOAT_EQ(value, static_cast<float>(expected)) << name;
}

void expectIntUniform(const gl::Program& program, const std::string& name, int expected) {
    const GLint location = program.uniformLocation(name.c_str());
    ASSERT_GE(location, 0) << name;
    GLint value = -1;
    glGetUniformiv(program.id(), location, &value);
    EXPECT_EQ(value, expected) << name;
}

void expectInitialisersHoldTheScene(const Scene& s) {
    const gl::Program program = compileExport(s);
    expectVec3Uniform(program, "u_ka", s.objects[0].material.ambient);
    expectVec3Uniform(program, "u_kd", s.objects[0].material.diffuse);
    expectVec3Uniform(program, "u_ks", s.objects[0].material.specular);
    expectVec3Uniform(program, "u_ambient_light", s.ambient_light);
    expectFloatUniform(program, "u_shininess", s.objects[0].material.shininess);
    expectIntUniform(program, "u_lighting_model", s.model == LightingModel::Phong ? 0 : 1);
    expectIntUniform(program, "u_energy_normalized", s.options.energy_normalized ? 1 : 0);
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const Light& l = s.lights[i];
        const std::string at = "[" + std::to_string(i) + "]";
        expectVec3Uniform(program, "u_light_position" + at, l.position);
        expectVec3Uniform(program, "u_light_direction" + at, l.direction);
        expectVec3Uniform(program, "u_light_color" + at, l.color);
        expectVec3Uniform(program, "u_light_attenuation" + at,
                          {l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic});
        expectFloatUniform(program, "u_light_cutoff_deg" + at, l.cutoff_deg);
        expectFloatUniform(program, "u_light_exponent" + at, l.exponent);
        expectFloatUniform(program, "u_light_soft_edge_deg" + at, l.soft_edge_deg);
        expectIntUniform(program, "u_light_type" + at,
                         l.type == LightType::Directional ? 0 : l.type == LightType::Point ? 1 : 2);
        expectIntUniform(program, "u_light_enabled" + at, l.enabled ? 1 : 0);
    }
}

TEST_F(CodeExportGl, ExamplesCompileAndTheInitialisersHoldTheirValues) {
    for (const char* name :
         {"gold-sphere.json", "spot-on-plane.json", "attenuation-falloff.json", "chrome-torus.json", "material-chart.json"}) {
        SCOPED_TRACE(name);
        expectInitialisersHoldTheScene(loadPreset(fs::path(SHADELAB_EXAMPLES_DIR) / name).scene);
    }
}

TEST_F(CodeExportGl, NoLightsCompiles) {
    Scene s = defaultScene();
    s.lights.clear();
    expectInitialisersHoldTheScene(s);
}

}  // namespace
}  // namespace shadelab
