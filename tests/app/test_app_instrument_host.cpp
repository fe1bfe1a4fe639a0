// The explorer's instrument host: its list of instruments, the routing of the instruments' keys, the
// start-up options and the pane split they share. Nothing here needs a GL context or an ImGui frame.
#include "instrument_host.h"

#include "shadelab/scene.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shadelab::app {
namespace {

InstrumentHost hostWith(std::vector<std::string> open) {
    InstrumentOptions options;
    options.open = std::move(open);
    return InstrumentHost(options);
}

}  // namespace

TEST(InstrumentHost, ListsEachInstrumentOnceByName) {
    const InstrumentHost host{InstrumentOptions{}};
    std::set<std::string> names;
    for (const auto& instrument : host.instruments()) {
        ASSERT_NE(instrument, nullptr);
        EXPECT_TRUE(names.insert(instrument->name()).second) << "twice: " << instrument->name();
    }
    const std::set<std::string> expected{"probe", "compare", "false-colour", "overlays", "shaders",
                                         "plots", "export",  "lecture",      "challenge", "outline"};
    EXPECT_EQ(names, expected);
}

TEST(InstrumentHost, RoutesEachInstrumentKeyAndLeavesTheOthers) {
    InstrumentHost host{InstrumentOptions{}};
    EXPECT_EQ(host.viewLayout(), ViewLayout::Single);
    EXPECT_TRUE(host.runCommand(Command::ToggleCompare));
    EXPECT_EQ(host.viewLayout(), ViewLayout::CompareAB);
    EXPECT_TRUE(host.runCommand(Command::ToggleShadingTriptych));
    EXPECT_EQ(host.viewLayout(), ViewLayout::ShadingTriptych);
    EXPECT_TRUE(host.runCommand(Command::ToggleShadingTriptych));
    EXPECT_EQ(host.viewLayout(), ViewLayout::Single);

    EXPECT_FALSE(host.paneRequests().rendererWireframe());
    EXPECT_TRUE(host.runCommand(Command::ToggleWireframe));
    EXPECT_TRUE(host.paneRequests().rendererWireframe());
    // A false-colour view covers the drawn scene: the renderers stop drawing the wireframe under it.
    EXPECT_TRUE(host.runCommand(Command::FalseColorNDotL));
    EXPECT_FALSE(host.paneRequests().rendererWireframe());
    EXPECT_FALSE(host.coversPane(0));  // nothing computed yet: the shaded scene stays visible
    EXPECT_TRUE(host.runCommand(Command::FalseColorNDotL));  // the same key goes back
    EXPECT_TRUE(host.paneRequests().rendererWireframe());

    EXPECT_FALSE(host.claimsPress(0));
    EXPECT_TRUE(host.claimsPress(kModControl));  // Ctrl+click probes at any time
    EXPECT_TRUE(host.runCommand(Command::ToggleProbeTool));
    EXPECT_TRUE(host.claimsPress(0));

    // Keys of the explorer and of the scene are no instrument's.
    for (Command other : {Command::Save, Command::Undo, Command::ShadingFlat, Command::TermsSum, Command::ResetCamera})
        EXPECT_FALSE(host.runCommand(other));
}

TEST(InstrumentHost, StartupOptionsOpenTheirInstruments) {
    const InstrumentHost host = hostWith({"compare", "wireframe", "probe"});
    EXPECT_EQ(host.viewLayout(), ViewLayout::CompareAB);
    EXPECT_TRUE(host.paneRequests().rendererWireframe());
    EXPECT_TRUE(host.claimsPress(0));
    EXPECT_EQ(hostWith({"shading"}).viewLayout(), ViewLayout::ShadingTriptych);
}

TEST(InstrumentHost, TheSplitGivesEachPaneItsSceneAndTheHeatMapAPaneOfItsOwn) {
    InstrumentHost host = hostWith({"compare"});
    const Scene a = defaultScene();
    host.layout(PaneRect{0.0f, 0.0f, 603.0f, 200.0f}, 200, 1.0f, 1.0f);
    ASSERT_EQ(host.panes().size(), 2u);
    EXPECT_EQ(host.paneScenes(a).size(), 2u);
    EXPECT_EQ(host.panePixels(1).height, 200);

    ASSERT_TRUE(host.runCommand(Command::ToggleDifference));
    host.layout(PaneRect{0.0f, 0.0f, 603.0f, 200.0f}, 200, 1.0f, 1.0f);
    EXPECT_EQ(host.panes().size(), 3u);
    EXPECT_EQ(host.paneScenes(a).size(), 2u);  // the third pane shows |A - B|, not a scene
    EXPECT_EQ(host.widgetRects().count("pane.2"), 1u);

    ASSERT_TRUE(host.runCommand(Command::ToggleCompare));
    host.layout(PaneRect{0.0f, 0.0f, 603.0f, 200.0f}, 200, 1.0f, 1.0f);
    EXPECT_EQ(host.panes().size(), 1u);
    EXPECT_EQ(host.widgetRects().count("pane.1"), 0u);
}

}  // namespace shadelab::app
