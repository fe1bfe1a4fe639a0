// The explorer's side of the false-colour term views (term_views.h, shortcuts.h): their keys, which
// light a view moves to when it is switched on, and the light names of the selector.
#include "shortcuts.h"
#include "term_views.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shadelab::app {
namespace {

Light lightOf(LightType type) {
    Light l;
    l.type = type;
    return l;
}

TEST(FalseColorViews, KeysEightNineZeroMinusToggleTheFourViews) {
    EXPECT_EQ(commandForKey(GLFW_KEY_8, 0), Command::FalseColorNDotL);
    EXPECT_EQ(commandForKey(GLFW_KEY_9, 0), Command::FalseColorAttenuation);
    EXPECT_EQ(commandForKey(GLFW_KEY_0, 0), Command::FalseColorSpot);
    EXPECT_EQ(commandForKey(GLFW_KEY_MINUS, 0), Command::FalseColorNormal);
    std::set<std::string> keys;
    for (FalseColorView view : kFalseColorViews) {
        // The uv, texture, D and F views have no key (menu, window and --view only).
        if (usesMaps(view) || view == FalseColorView::Distribution || view == FalseColorView::Fresnel)
            EXPECT_STREQ(falseColorKey(view), "");
        else keys.insert(falseColorKey(view));
        EXPECT_NE(std::string(falseColorDescription(view)), "");
    }
    EXPECT_EQ(keys, (std::set<std::string>{"8", "9", "0", "-"}));
    // The key the menu shows is the key the table binds.
    for (const Shortcut& s : shortcutTable()) {
        if (const auto view = falseColorViewFor(s.command)) {
            EXPECT_EQ(std::string(s.keys), falseColorKey(*view));
        }
    }
    EXPECT_EQ(falseColorViewFor(Command::FalseColorSpot), FalseColorView::Spot);
    EXPECT_FALSE(falseColorViewFor(Command::TermsSum).has_value());
}

TEST(FalseColorViews, AreADisplayModeThatLeavesTheSceneAlone) {
    for (Command c : {Command::FalseColorNDotL, Command::FalseColorAttenuation, Command::FalseColorSpot,
                      Command::FalseColorNormal}) {
        Scene scene = defaultScene();
        EXPECT_FALSE(applySceneCommand(c, scene));
        EXPECT_EQ(scene, defaultScene()) << "nothing of the view goes into the scene (or a preset)";
    }
}

TEST(FalseColorViews, SwitchingOnMovesToALightThatSuitsTheView) {
    Scene scene = defaultScene();
    scene.lights = {lightOf(LightType::Directional), lightOf(LightType::Point), lightOf(LightType::Spot)};
    EXPECT_EQ(preferredLight(scene, FalseColorView::NDotL, 0), 0) << "every light has an n·l";
    EXPECT_EQ(preferredLight(scene, FalseColorView::Attenuation, 0), 1) << "the directional light has no attenuation";
    EXPECT_EQ(preferredLight(scene, FalseColorView::Attenuation, 2), 2) << "a spot light attenuates too";
    EXPECT_EQ(preferredLight(scene, FalseColorView::Spot, 0), 2);
    EXPECT_EQ(preferredLight(scene, FalseColorView::Spot, 1), 2);
    EXPECT_EQ(preferredLight(scene, FalseColorView::NDotL, 7), 0) << "a light that is gone";
    scene.lights = {lightOf(LightType::Point)};
    EXPECT_EQ(preferredLight(scene, FalseColorView::Spot, 0), 0) << "no spot light: stay (the view says why)";
    scene.lights.clear();
    EXPECT_EQ(preferredLight(scene, FalseColorView::NDotL, 3), 0);
}

TEST(FalseColorViews, LightsAreNamedFromOneAsInThePanel) {
    Scene scene = defaultScene();
    scene.lights = {lightOf(LightType::Point), lightOf(LightType::Spot)};
    scene.lights[1].enabled = false;
    EXPECT_EQ(lightChoiceLabel(scene, 0), "light 1 (point)");
    EXPECT_EQ(lightChoiceLabel(scene, 1), "light 2 (spot, off)");
    EXPECT_EQ(lightChoiceLabel(scene, 2), "light 3 (none)");
}

}  // namespace
}  // namespace shadelab::app
