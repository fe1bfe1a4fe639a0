// One GLSL file per lighting model (lighting_models.h's glsl_file): the key's bits, the defines and
// the "<lighting model>" include that pulls the file in. No GL context is needed.
#include "shader_variant.h"

#include "shadelab/embedded_shaders.h"
#include "shadelab/lighting_models.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

namespace shadelab::gl {
namespace {

TEST(GlModelFiles, EveryLightingModelHasItsOwnBitsAndFile) {
    ASSERT_LE(lightingModels().size(), kMaxLightingModels);
    std::set<std::uint64_t> bits;
    const VariantKey generic{.point_lights = 1, .generic = true};
    const std::string all = lightingModelChunk(generic);
    for (const LightingModelInfo& m : lightingModels()) {
        const VariantKey key{.model = m.id, .point_lights = 1};
        EXPECT_TRUE(bits.insert(key.bits()).second) << m.key;
        EXPECT_EQ(lightingModelChunk(key), std::string("#include \"") + m.glsl_file + "\"\n") << m.key;
        EXPECT_NE(embeddedShader(m.glsl_file), "") << m.glsl_file << " is not embedded";
        EXPECT_NE(embeddedShader(m.glsl_file).find("vec3 modelSpecular(float n_dot_l, vec3 n, vec3 l, vec3 v, vec3 k_s) {"),
                  std::string::npos)
            << m.glsl_file;
        const std::string id = std::to_string(static_cast<int>(m.id));
        EXPECT_NE(variantDefines(key).find("#define LIGHTING_MODEL " + id + "\n"), std::string::npos) << m.key;
        // The generic program holds every model under its own name and picks one by u_modes.x.
        EXPECT_NE(all.find(std::string("#include \"") + m.glsl_file + "\""), std::string::npos) << m.key;
        EXPECT_NE(all.find("if (u_modes.x == " + id + ") return modelSpecular" + id + "("), std::string::npos) << m.key;
    }
    // The model field has room for kMaxLightingModels ids and no more.
    const VariantKey last{.model = static_cast<LightingModel>(kMaxLightingModels - 1)};
    const VariantKey beyond{.model = static_cast<LightingModel>(kMaxLightingModels)};
    EXPECT_EQ((last.bits() >> 2) & 7u, kMaxLightingModels - 1);
    EXPECT_THROW(beyond.bits(), std::invalid_argument);
}

TEST(GlModelFiles, TheLightingModelIncludeNeedsAModel) {
    const ShaderLibrary library = ShaderLibrary::embedded();
    EXPECT_THROW(assembleStage(library, "surface.frag", variantDefines(VariantKey{}), "no model"), std::runtime_error);
    const ShaderSource source = assembleStage(library, "surface.frag", variantDefines(VariantKey{}), "model",
                                              lightingModelChunk(VariantKey{}));
    EXPECT_NE(std::find(source.file_names.begin(), source.file_names.end(), std::string(kLightingModelInclude)),
              source.file_names.end());
    EXPECT_NE(std::find(source.file_names.begin(), source.file_names.end(), info(VariantKey{}.model).glsl_file),
              source.file_names.end());
}

}  // namespace
}  // namespace shadelab::gl
