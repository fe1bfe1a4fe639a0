// Links as presets (link_loader.h, cpu tier): preset= with fields on top, a link's scene with fields,
// and each refusal naming the parameter and its fault in the words --sweep uses. (In this suite because
// it compares a field with a --sweep of the same value.)
#include "shadelab/link_loader.h"

#include "shadelab/contact_sheet.h"
#include "shadelab/preset.h"
#include "shadelab/scene_link.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = SHADELAB_EXAMPLES_DIR;

std::string refusal(const std::string& link) {
    try {
        (void)loadLink(link, kExamples);
    } catch (const LinkError& error) {
        return error.what();
    }
    return "(accepted)";
}

TEST(LinkLoader, FieldsAreSetOnTopOfAnExamplePreset) {
    const LoadedLink link =
        loadLink("http://127.0.0.1:8080/index.html?preset=lecture/03-plus-specular&material.shininess=64&model=blinn-phong",
                 kExamples);
    Scene expected = loadPreset(kExamples / "lecture" / "03-plus-specular.json").scene;
    expected.objects[0].material.shininess = 64.0;
    expected.model = LightingModel::BlinnPhong;
    EXPECT_EQ(link.scene, expected);
    EXPECT_EQ(link.base_dir, kExamples / "lecture");
    EXPECT_EQ(link.source_name, (kExamples / "lecture" / "03-plus-specular.json").string());
}

TEST(LinkLoader, ThePagesOwnParametersAreNotFields) {
    // The page's ui, size, lecture and challenge (kPageParameters) choose how it shows the scene: the
    // scene is the preset's, as shadelab-render reads the same link.
    const LoadedLink link = loadLink("?preset=gold-sphere&ui=0&size=320x240&lecture=3&challenge=gold", kExamples);
    EXPECT_EQ(link.scene, loadPreset(kExamples / "gold-sphere.json").scene);
}

TEST(LinkLoader, AFieldGivesTheSameSceneAsASweepOfThatValue) {
    const LoadedPreset gold = loadPreset(kExamples / "gold-sphere.json");
    const std::string argument = "lights[0].color=[0.5,1,0.25]";
    const ContactSheetPlan plan = planContactSheet(gold.scene, {parseSweep(argument)}, kExamples, "gold-sphere.json");
    const LoadedLink link = loadLink("?preset=gold-sphere&lights[0].color=%5B0.5,1,0.25%5D", kExamples);
    EXPECT_EQ(link.scene, plan.cells.front().scene);
}

TEST(LinkLoader, FieldsApplyToALinksSceneToo) {
    const LoadedPreset crate = loadPreset(kExamples / "crate.json");
    const SceneLink made = makeSceneLink(crate.scene, crate.resolved(), kExamples, kDefaultWebUrl);
    const LoadedLink link = loadLink(made.url + "&shading=flat", kExamples);
    EXPECT_EQ(link.scene.shading, ShadingModel::Flat);
    EXPECT_EQ(link.source_name, "link");
    EXPECT_EQ(link.files.texture(link.scene.objects[0].material.diffuse_map->path),
              kExamples / "textures" / "crate-diffuse.png");
}

TEST(LinkLoader, EachRefusalNamesTheParameterAndItsFault) {
    const struct {
        const char* link;
        const char* fault;
    } cases[] = {
        {"?preset=lecture/99-no-such-step", "link parameter preset=lecture/99-no-such-step: no such example preset"},
        {"?preset=../CMakeLists", "\"..\" is not a folder or preset name"},
        {"?preset=lecture/lecture", "link parameter preset=lecture/lecture: "},
        {"?material.shininess=64", "the link names no scene: it needs scene=... (Copy link) or preset=NAME"},
        {"?preset=gold-sphere&scene=jAA", "the link gives both scene= and preset=gold-sphere"},
        {"?preset=gold-sphere&material.shinyness=64", "link field material.shinyness=64: "
                                                      "material.shinyness: unknown key (not a preset field); did you "
                                                      "mean \"shininess\"?"},
        {"?preset=gold-sphere&material.shininess=-1", "link field material.shininess=-1: "},
        {"?preset=gold-sphere&material.shininess=5x", "link field material.shininess=5x: value \"5x\" is not a JSON value"},
        {"?preset=gold-sphere&model=phong-ish", "link field model=phong-ish: "},
        {"?preset=gold-sphere&lights[7].color=[1,0,0]", "link field lights[7].color=[1,0,0]: lights[7]: no such element; "
                                                        "lights has 2 element(s)"},
        {"?preset=gold-sphere&lights[0]color=1", "link field lights[0]color=1: field path \"lights[0]color\": expected '.' "
                                                 "or '[' after \"lights[0]\""},
        {"?preset=gold-sphere&material.shininess=5,50", "link field material.shininess=5,50: value \"5,50\" is not a JSON value"},
        {"?preset=gold-sphere&model=phong&model=blinn-phong", "link field model=blinn-phong: model overlaps model of the "
                                                              "earlier link field model=phong; set each field once"},
        {"?preset=gold-sphere&lights[0].color=[1,1,1]&lights[0].color[0]=0.5",
         "link field lights[0].color[0]=0.5: lights[0].color[0] overlaps lights[0].color"},
        {"?preset=gold-sphere&material.shininess=", "link field material.shininess=: value \"\" is not a JSON value"},
        {"#scene=q", "unknown format 'q'"},
    };
    for (const auto& c : cases) {
        const std::string message = refusal(c.link);
        EXPECT_NE(message.find(c.fault), std::string::npos) << c.link << "\n  got:      " << message
                                                            << "\n  expected: ..." << c.fault << "...";
    }
}

}  // namespace
}  // namespace shadelab
