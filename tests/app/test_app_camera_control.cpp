// Mouse gestures on the viewport: which gesture runs and what it does to the Scene's camera.
#include "camera_control.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shadelab::app {
namespace {

Camera frontCamera() {
    Camera c;
    c.eye = {0.0, 0.0, 4.0};
    c.target = {0.0, 0.0, 0.0};
    c.up = {0.0, 1.0, 0.0};
    return c;
}

double distance(const Camera& c) { return glm::length(c.eye - c.target); }

TEST(CameraControl, LeftDragOrbitsAroundTheTargetAtConstantDistance) {
    CameraControl control;
    Camera camera = frontCamera();
    control.beginDrag(MouseButton::Left, 100.0, 100.0, camera);
    EXPECT_EQ(control.gesture(), CameraGesture::Orbit);
    ASSERT_TRUE(control.dragTo(160.0, 100.0, 800.0, 600.0, camera));
    EXPECT_NEAR(distance(camera), 4.0, 1e-12);
    EXPECT_EQ(camera.target, Vec3(0.0));
    EXPECT_GT(std::abs(camera.eye.x), 0.5) << "a horizontal drag swings the eye sideways";
    EXPECT_NEAR(camera.eye.y, 0.0, 1e-12) << "a horizontal drag does not change the elevation";
}

TEST(CameraControl, HorizontalDragsInOppositeDirectionsMirrorEachOther) {
    Camera right = frontCamera(), left = frontCamera();
    CameraControl a, b;
    a.beginDrag(MouseButton::Left, 0.0, 0.0, right);
    a.dragTo(50.0, 0.0, 800.0, 600.0, right);
    b.beginDrag(MouseButton::Left, 0.0, 0.0, left);
    b.dragTo(-50.0, 0.0, 800.0, 600.0, left);
    EXPECT_NEAR(right.eye.x, -left.eye.x, 1e-12);
    EXPECT_NEAR(right.eye.z, left.eye.z, 1e-12);
}

TEST(CameraControl, VerticalDragChangesElevationAndStopsShortOfThePole) {
    CameraControl control;
    Camera camera = frontCamera();
    control.beginDrag(MouseButton::Left, 0.0, 0.0, camera);
    ASSERT_TRUE(control.dragTo(0.0, 50.0, 800.0, 600.0, camera));
    EXPECT_GT(camera.eye.y, 0.5) << "dragging down lifts the eye (pitch += dy)";
    // Dragging far past the pole keeps a usable camera: the eye never reaches the up axis.
    control.dragTo(0.0, 5000.0, 800.0, 600.0, camera);
    const Vec3 view = glm::normalize(camera.target - camera.eye);
    EXPECT_LT(std::abs(glm::dot(view, camera.up)), 1.0 - 1e-6);
    EXPECT_NEAR(distance(camera), 4.0, 1e-9);
}

TEST(CameraControl, SuccessiveMovesAccumulateLikeOneMove) {
    Camera stepped = frontCamera(), direct = frontCamera();
    CameraControl a, b;
    a.beginDrag(MouseButton::Left, 0.0, 0.0, stepped);
    for (int i = 1; i <= 10; ++i) a.dragTo(8.0 * i, 3.0 * i, 800.0, 600.0, stepped);
    b.beginDrag(MouseButton::Left, 0.0, 0.0, direct);
    b.dragTo(80.0, 30.0, 800.0, 600.0, direct);
    EXPECT_NEAR(glm::length(stepped.eye - direct.eye), 0.0, 1e-9);
}

TEST(CameraControl, RightAndMiddleDragPanTargetAndEyeTogether) {
    for (MouseButton button : {MouseButton::Right, MouseButton::Middle}) {
        CameraControl control;
        Camera camera = frontCamera();
        control.beginDrag(button, 0.0, 0.0, camera);
        EXPECT_EQ(control.gesture(), CameraGesture::Pan);
        ASSERT_TRUE(control.dragTo(30.0, -20.0, 800.0, 600.0, camera));
        const Vec3 target_moved = camera.target - frontCamera().target;
        const Vec3 eye_moved = camera.eye - frontCamera().eye;
        EXPECT_GT(glm::length(target_moved), 0.0);
        EXPECT_NEAR(glm::length(target_moved - eye_moved), 0.0, 1e-12) << "panning translates, it does not rotate";
        EXPECT_NEAR(target_moved.z, 0.0, 1e-12) << "the pan stays in the view plane";
        EXPECT_NEAR(distance(camera), 4.0, 1e-12);
    }
}

TEST(CameraControl, PanFollowsTheCursorAtTheTargetsDepth) {
    // 2 * d * tan(fov/2) scene units span the viewport height at the target's depth.
    CameraControl control;
    Camera camera = frontCamera();
    const double height = 600.0;
    control.beginDrag(MouseButton::Right, 0.0, 0.0, camera);
    control.dragTo(0.0, 60.0, 800.0, height, camera);
    const double expected = 60.0 * 2.0 * 4.0 * std::tan(camera.fov_deg * M_PI / 360.0) / height;
    EXPECT_NEAR(glm::length(camera.target), expected, 1e-9);
}

TEST(CameraControl, PanFollowsTheCursorInAViewNarrowerThanTheComposedAspect) {
    // A square viewport of a 16:9 composition shows a wider vertical field of view (viewFovDeg).
    CameraControl control;
    Camera camera = frontCamera();
    camera.aspect = 16.0 / 9.0;
    const double side = 600.0;
    const double fov = viewFovDeg(camera, 1.0);
    ASSERT_GT(fov, camera.fov_deg);
    control.beginDrag(MouseButton::Right, 0.0, 0.0, camera);
    control.dragTo(0.0, 60.0, side, side, camera);
    EXPECT_NEAR(glm::length(camera.target), 60.0 * 2.0 * 4.0 * std::tan(fov * M_PI / 360.0) / side, 1e-9);
}

TEST(CameraControl, NothingHappensWithoutAGesture) {
    CameraControl control;
    Camera camera = frontCamera();
    EXPECT_FALSE(control.dragTo(50.0, 50.0, 800.0, 600.0, camera));
    EXPECT_EQ(camera, frontCamera());
    control.beginDrag(MouseButton::Left, 0.0, 0.0, camera);
    control.endDrag();
    EXPECT_EQ(control.gesture(), CameraGesture::None);
    EXPECT_FALSE(control.dragTo(50.0, 50.0, 800.0, 600.0, camera));
    EXPECT_EQ(camera, frontCamera());
}

TEST(CameraControl, AMoveOfZeroPixelsChangesNothing) {
    CameraControl control;
    Camera camera = frontCamera();
    control.beginDrag(MouseButton::Left, 10.0, 10.0, camera);
    EXPECT_FALSE(control.dragTo(10.0, 10.0, 800.0, 600.0, camera));
    EXPECT_EQ(camera, frontCamera());
}

TEST(CameraControl, WheelZoomsTowardsTheTarget) {
    Camera camera = frontCamera();
    ASSERT_TRUE(CameraControl::zoom(1.0, camera));
    EXPECT_NEAR(distance(camera), 4.0 * 0.9, 1e-12);
    ASSERT_TRUE(CameraControl::zoom(-2.0, camera));
    EXPECT_NEAR(distance(camera), 4.0 * 0.9 / 0.81, 1e-12);
    EXPECT_EQ(camera.target, Vec3(0.0));
    EXPECT_FALSE(CameraControl::zoom(0.0, camera));
    EXPECT_FALSE(CameraControl::zoom(std::numeric_limits<double>::quiet_NaN(), camera));
}

TEST(CameraControl, KeepsFieldOfViewAndClipPlanes) {
    Camera camera = frontCamera();
    camera.fov_deg = 30.0;
    camera.near = 0.5;
    camera.far = 50.0;
    CameraControl control;
    control.beginDrag(MouseButton::Left, 0.0, 0.0, camera);
    control.dragTo(40.0, 40.0, 800.0, 600.0, camera);
    CameraControl::zoom(3.0, camera);
    EXPECT_EQ(camera.fov_deg, 30.0);
    EXPECT_EQ(camera.near, 0.5);
    EXPECT_EQ(camera.far, 50.0);
}

TEST(CameraControl, ADegenerateCameraIsLeftAlone) {
    Camera camera = frontCamera();
    camera.eye = camera.target;  // no view direction: there is no orbit to derive
    CameraControl control;
    control.beginDrag(MouseButton::Left, 0.0, 0.0, camera);
    EXPECT_EQ(control.gesture(), CameraGesture::None);
    EXPECT_FALSE(control.dragTo(40.0, 0.0, 800.0, 600.0, camera));
    EXPECT_FALSE(CameraControl::zoom(1.0, camera));
    EXPECT_EQ(camera.eye, camera.target);
}

}  // namespace
}  // namespace shadelab::app
