// Undo and redo as Scene snapshots (app/edit_history.h): steps, redo dropped by a new edit, the bound,
// and the labels the Edit menu shows.
#include "edit_history.h"

#include "shadelab/lighting_models.h"

#include <gtest/gtest.h>

namespace shadelab::app {
namespace {

Scene withShininess(double shininess) {
    Scene scene = defaultScene();
    scene.objects[0].material.shininess = shininess;
    return scene;
}

TEST(EditHistory, UndoAndRedoWalkTheRecordedScenes) {
    EditHistory history(withShininess(51.2));
    EXPECT_FALSE(history.canUndo());
    EXPECT_EQ(history.undoLabel(), "Undo");
    EXPECT_FALSE(history.record(withShininess(51.2)));  // no change, no step
    EXPECT_TRUE(history.record(withShininess(102.4)));
    EXPECT_EQ(history.undoLabel(), "Undo material.shininess 51.2 → 102.4");
    EXPECT_EQ(history.undo().objects[0].material.shininess, 51.2);
    EXPECT_EQ(history.redoLabel(), "Redo material.shininess 51.2 → 102.4");
    EXPECT_EQ(history.redo().objects[0].material.shininess, 102.4);
    EXPECT_FALSE(history.canRedo());
}

TEST(EditHistory, ANewEditAfterUndoDropsWhatRedoWouldHaveReached) {
    EditHistory history(withShininess(10));
    history.record(withShininess(20));
    history.record(withShininess(30));
    history.undo();
    history.undo();
    EXPECT_TRUE(history.record(withShininess(99)));
    EXPECT_FALSE(history.canRedo());
    ASSERT_EQ(history.steps().size(), 2u);
    EXPECT_EQ(history.jumpTo(0).objects[0].material.shininess, 10);
    EXPECT_EQ(history.jumpTo(1).objects[0].material.shininess, 99);
    EXPECT_EQ(history.jumpTo(7).objects[0].material.shininess, 99);  // out of range: stays
}

TEST(EditHistory, HoldsAtMostItsBoundDroppingTheOldest) {
    EditHistory history(withShininess(1), 4);
    for (int i = 2; i <= 10; ++i) history.record(withShininess(i));
    ASSERT_EQ(history.steps().size(), 4u);
    EXPECT_EQ(history.steps().front().scene.objects[0].material.shininess, 7);
    EXPECT_EQ(history.currentScene().objects[0].material.shininess, 10);
    int undone = 0;
    while (history.canUndo()) {
        history.undo();
        ++undone;
    }
    EXPECT_EQ(undone, 3);
    EXPECT_EQ(kMaxHistorySteps, 256u);
}

TEST(EditHistory, ResetStartsOverWithOneStep) {
    EditHistory history(withShininess(1));
    history.record(withShininess(2));
    history.reset(withShininess(5), "open gold-sphere.json");
    EXPECT_EQ(history.steps().size(), 1u);
    EXPECT_EQ(history.steps()[0].label, "open gold-sphere.json");
    EXPECT_TRUE(history.record(defaultScene(), "open default scene"));
    EXPECT_EQ(history.undoLabel(), "Undo open default scene");
}

TEST(EditHistory, DescribesWhatChangedInFieldPaths) {
    const Scene base = defaultScene();
    Scene moved = base;
    moved.lights[0].position = {0.0, 2.0, 2.5};
    EXPECT_EQ(describeChange(base, moved).rfind("lights[0].position [", 0), 0u) << describeChange(base, moved);
    Scene orbit = base;
    orbit.camera.eye = {1.0, 2.0, 3.0};
    orbit.camera.fov_deg = 30.0;
    EXPECT_EQ(describeChange(base, orbit), "camera (2 values)");
    Scene many = orbit;
    many.objects[0].material.shininess = 3.0;
    EXPECT_EQ(describeChange(base, many), "3 changes");
    EXPECT_EQ(describeChange(base, base), "no change");
    Scene model = base;
    model.model = nextModel(base.model);
    EXPECT_NE(describeChange(base, model).find("model "), std::string::npos) << describeChange(base, model);
}

}  // namespace
}  // namespace shadelab::app
