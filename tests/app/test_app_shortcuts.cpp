// Keyboard shortcuts: the table the help window shows is the one the key handler uses.
#include "shortcuts.h"

#include "slider_mappings.h"

#include "shadelab/lighting_models.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace shadelab::app {
namespace {

TEST(Shortcuts, TheIssuesKeysAreBound) {
    EXPECT_EQ(commandForKey(GLFW_KEY_B, 0), Command::NextLightingModel);
    EXPECT_EQ(commandForKey(GLFW_KEY_1, 0), Command::ShadingFlat);
    EXPECT_EQ(commandForKey(GLFW_KEY_2, 0), Command::ShadingGouraud);
    EXPECT_EQ(commandForKey(GLFW_KEY_3, 0), Command::ShadingPhong);
    EXPECT_EQ(commandForKey(GLFW_KEY_S, 0), Command::Screenshot);
    EXPECT_EQ(commandForKey(GLFW_KEY_H, 0), Command::ToggleHelp);
    EXPECT_EQ(commandForKey(GLFW_KEY_F1, 0), Command::ToggleHelp);
    EXPECT_EQ(commandForKey(GLFW_KEY_S, GLFW_MOD_CONTROL), Command::Save);
    EXPECT_EQ(commandForKey(GLFW_KEY_O, GLFW_MOD_CONTROL), Command::Open);
    EXPECT_EQ(commandForKey(GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT), Command::SaveAs);
}

TEST(Shortcuts, ModifiersMustMatchButLocksAreIgnored) {
    EXPECT_EQ(commandForKey(GLFW_KEY_B, GLFW_MOD_CAPS_LOCK), Command::NextLightingModel);
    EXPECT_EQ(commandForKey(GLFW_KEY_1, GLFW_MOD_NUM_LOCK), Command::ShadingFlat);
    EXPECT_EQ(commandForKey(GLFW_KEY_S, GLFW_MOD_CONTROL | GLFW_MOD_CAPS_LOCK), Command::Save);
    EXPECT_FALSE(commandForKey(GLFW_KEY_B, GLFW_MOD_CONTROL).has_value());
    EXPECT_FALSE(commandForKey(GLFW_KEY_O, 0).has_value());
    EXPECT_FALSE(commandForKey(GLFW_KEY_Z, 0).has_value());
}

TEST(Shortcuts, TableHasNoConflictsAndEveryEntryIsReachable) {
    std::set<std::pair<int, int>> seen;
    for (const Shortcut& s : shortcutTable()) {
        EXPECT_TRUE(seen.insert({s.key, s.mods}).second) << s.keys << " is bound twice";
        EXPECT_EQ(commandForKey(s.key, s.mods), s.command) << s.keys;
        EXPECT_NE(std::string(s.description), "") << s.keys;
        EXPECT_NE(std::string(s.keys), "");
    }
    EXPECT_GE(seen.size(), 10u);
}

TEST(SceneCommands, NextLightingModelStepsThroughEveryModelAndWraps) {
    Scene scene = defaultScene();
    const LightingModel original = scene.model;
    std::set<LightingModel> seen{original};
    for (std::size_t i = 1; i < lightingModels().size(); ++i) {
        ASSERT_TRUE(applySceneCommand(Command::NextLightingModel, scene));
        EXPECT_TRUE(seen.insert(scene.model).second) << "B came back to " << toString(scene.model) << " early";
    }
    EXPECT_EQ(seen.size(), lightingModels().size());
    ASSERT_TRUE(applySceneCommand(Command::NextLightingModel, scene));
    EXPECT_EQ(scene.model, original);
}

TEST(SceneCommands, ShadingKeysSetTheShadingModel) {
    Scene scene = defaultScene();
    scene.shading = ShadingModel::Phong;
    EXPECT_TRUE(applySceneCommand(Command::ShadingFlat, scene));
    EXPECT_EQ(scene.shading, ShadingModel::Flat);
    EXPECT_TRUE(applySceneCommand(Command::ShadingGouraud, scene));
    EXPECT_EQ(scene.shading, ShadingModel::Gouraud);
    EXPECT_TRUE(applySceneCommand(Command::ShadingPhong, scene));
    EXPECT_EQ(scene.shading, ShadingModel::Phong);
    EXPECT_FALSE(applySceneCommand(Command::ShadingPhong, scene)) << "already Phong: nothing changed";
}

TEST(SceneCommands, ShininessStepsDoubleAndHalveWithinTheSlider) {
    Scene scene = defaultScene();
    scene.objects[0].material.shininess = 8.0;
    EXPECT_TRUE(applySceneCommand(Command::ShininessUp, scene));
    EXPECT_EQ(scene.objects[0].material.shininess, 16.0);
    EXPECT_TRUE(applySceneCommand(Command::ShininessDown, scene));
    EXPECT_TRUE(applySceneCommand(Command::ShininessDown, scene));
    EXPECT_EQ(scene.objects[0].material.shininess, 4.0);

    scene.objects[0].material.shininess = 600.0;
    EXPECT_TRUE(applySceneCommand(Command::ShininessUp, scene));
    EXPECT_EQ(scene.objects[0].material.shininess, kShininessSliderMax);
    EXPECT_FALSE(applySceneCommand(Command::ShininessUp, scene));
    scene.objects[0].material.shininess = 1.5;
    EXPECT_TRUE(applySceneCommand(Command::ShininessDown, scene));
    EXPECT_EQ(scene.objects[0].material.shininess, kShininessSliderMin);
    EXPECT_FALSE(applySceneCommand(Command::ShininessDown, scene));
}

TEST(SceneCommands, EnergyNormalisationToggles) {
    Scene scene = defaultScene();
    ASSERT_FALSE(scene.options.energy_normalized);
    EXPECT_TRUE(applySceneCommand(Command::ToggleEnergyNormalized, scene));
    EXPECT_TRUE(scene.options.energy_normalized);
}

TEST(Shortcuts, TheInstrumentKeysAreBound) {
    EXPECT_EQ(commandForKey(GLFW_KEY_4, 0), Command::TermsAmbientOnly);
    EXPECT_EQ(commandForKey(GLFW_KEY_5, 0), Command::TermsDiffuseOnly);
    EXPECT_EQ(commandForKey(GLFW_KEY_6, 0), Command::TermsSpecularOnly);
    EXPECT_EQ(commandForKey(GLFW_KEY_7, 0), Command::TermsSum);
    EXPECT_EQ(commandForKey(GLFW_KEY_V, 0), Command::ToggleProbeTool);
    EXPECT_EQ(commandForKey(GLFW_KEY_C, 0), Command::ToggleCompare);
    EXPECT_EQ(commandForKey(GLFW_KEY_T, 0), Command::ToggleShadingTriptych);
    EXPECT_EQ(commandForKey(GLFW_KEY_D, 0), Command::ToggleDifference);
    EXPECT_EQ(commandForKey(GLFW_KEY_W, 0), Command::ToggleWireframe);
    EXPECT_EQ(commandForKey(GLFW_KEY_G, 0), Command::TogglePlots);
    // Lecture mode reads N / P and PageDown / PageUp itself (instruments/lecture_window.h): none of
    // them may be an explorer shortcut, or one press would do two things.
    for (int key : {GLFW_KEY_N, GLFW_KEY_P, GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP})
        EXPECT_FALSE(commandForKey(key, 0).has_value()) << key;
}

TEST(SceneCommands, TermViewKeysShowOneTermOrTheSum) {
    Scene scene = defaultScene();
    EXPECT_TRUE(applySceneCommand(Command::TermsSpecularOnly, scene));
    EXPECT_EQ(scene.options.terms, (Terms{false, false, true}));
    EXPECT_FALSE(applySceneCommand(Command::TermsSpecularOnly, scene)) << "already specular only";
    EXPECT_TRUE(applySceneCommand(Command::TermsAmbientOnly, scene));
    EXPECT_EQ(scene.options.terms, (Terms{true, false, false}));
    EXPECT_TRUE(applySceneCommand(Command::TermsDiffuseOnly, scene));
    EXPECT_EQ(scene.options.terms, (Terms{false, true, false}));
    EXPECT_TRUE(applySceneCommand(Command::TermsSum, scene));
    EXPECT_EQ(scene.options.terms, Terms{});
    Scene expected = defaultScene();
    EXPECT_EQ(scene, expected) << "only the terms changed, and the sum is the default";
}

TEST(Shortcuts, ThePresentationKeysAreBound) {
    EXPECT_EQ(commandForKey(GLFW_KEY_F11, 0), Command::ToggleFullscreen);
    EXPECT_EQ(commandForKey(GLFW_KEY_TAB, 0), Command::TogglePresentation);
    EXPECT_EQ(commandForKey(GLFW_KEY_EQUAL, GLFW_MOD_CONTROL), Command::UiScaleUp);
    EXPECT_EQ(commandForKey(GLFW_KEY_KP_ADD, GLFW_MOD_CONTROL), Command::UiScaleUp);
    EXPECT_EQ(commandForKey(GLFW_KEY_MINUS, GLFW_MOD_CONTROL), Command::UiScaleDown);
    EXPECT_EQ(commandForKey(GLFW_KEY_0, GLFW_MOD_CONTROL), Command::UiScaleReset);
    // Without Ctrl, - and 0 stay the false-colour views.
    EXPECT_EQ(commandForKey(GLFW_KEY_MINUS, 0), Command::FalseColorNormal);
    EXPECT_EQ(commandForKey(GLFW_KEY_0, 0), Command::FalseColorSpot);
}

TEST(SceneCommands, AppCommandsLeaveTheSceneAlone) {
    for (Command c : {Command::Screenshot, Command::ToggleHelp, Command::Open, Command::Save, Command::SaveAs,
                      Command::Quit, Command::ResetCamera, Command::ToggleLightMarkers, Command::ToggleProbeTool,
                      Command::ToggleCompare, Command::ToggleShadingTriptych, Command::ToggleDifference,
                      Command::ToggleWireframe, Command::TogglePlots, Command::ToggleFullscreen,
                      Command::TogglePresentation, Command::UiScaleUp, Command::UiScaleDown, Command::UiScaleReset}) {
        Scene scene = defaultScene();
        EXPECT_FALSE(applySceneCommand(c, scene));
        EXPECT_EQ(scene, defaultScene());
    }
}

TEST(SceneCommands, ShininessStepsTheSelectedObject) {
    Scene scene = defaultScene();
    scene.objects.push_back(scene.objects[0]);
    scene.objects.push_back(scene.objects[0]);
    for (std::size_t i = 0; i < 3; ++i) scene.objects[i].material.shininess = 8.0 * static_cast<double>(i + 1);
    EXPECT_TRUE(applySceneCommand(Command::ShininessUp, scene, MaterialTarget{1, false}));
    EXPECT_EQ(scene.objects[0].material.shininess, 8.0);
    EXPECT_EQ(scene.objects[1].material.shininess, 32.0);
    EXPECT_EQ(scene.objects[2].material.shininess, 24.0);
    // An index past the end means the last object.
    EXPECT_TRUE(applySceneCommand(Command::ShininessDown, scene, MaterialTarget{7, false}));
    EXPECT_EQ(scene.objects[2].material.shininess, 12.0);
    EXPECT_EQ(scene.objects[1].material.shininess, 32.0);
}

TEST(SceneCommands, ShininessWithTheSharedMaterialEditsEveryObject) {
    Scene scene = defaultScene();
    scene.objects.push_back(scene.objects[0]);
    scene.objects[0].material.diffuse = {0.1, 0.2, 0.3};
    scene.objects[1].material.shininess = 16.0;
    EXPECT_TRUE(applySceneCommand(Command::ShininessUp, scene, MaterialTarget{1, true}));
    EXPECT_EQ(scene.objects[1].material.shininess, 32.0);
    EXPECT_EQ(scene.objects[0].material, scene.objects[1].material) << "the whole material is shared";
    // At the top of the range, the step is a no-op, but objects that differ still get the shared material.
    scene.objects[1].material.shininess = kShininessSliderMax;
    scene.objects[0].material.shininess = 3.0;
    EXPECT_TRUE(applySceneCommand(Command::ShininessUp, scene, MaterialTarget{1, true}));
    EXPECT_EQ(scene.objects[0].material.shininess, kShininessSliderMax);
    EXPECT_FALSE(applySceneCommand(Command::ShininessUp, scene, MaterialTarget{1, true}));
}

}  // namespace
}  // namespace shadelab::app
