// Tests of the camera and transform maths (camera.h).
#include "shadelab/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

void expectVecNear(const Vec3& actual, const Vec3& expected, double tolerance, const std::string& what = "") {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " component " << c;
}
template <typename Matrix>
void expectMatrixNear(const Matrix& actual, const Matrix& expected, double tolerance) {
    for (int col = 0; col < Matrix::length(); ++col)
        for (int row = 0; row < Matrix::length(); ++row)
            EXPECT_NEAR(actual[col][row], expected[col][row], tolerance) << "[" << col << "][" << row << "]";
}
Vec3 transformPoint(const glm::dmat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }
Vec3 transformVector(const glm::dmat4& m, const Vec3& v) { return Vec3(m * glm::dvec4(v, 0.0)); }

// Runs `f`, expecting std::invalid_argument whose message mentions `field`.
template <typename F>
void expectRefused(F&& f, const std::string& field) {
    try {
        f();
        ADD_FAILURE() << "expected std::invalid_argument naming " << field;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------- model and normal matrices

TEST(ModelMatrix, ScaleThenRotateThenTranslateByHand) {
    // (1,0,0) scaled by (2,1,1) -> (2,0,0); rotated 90 deg about z -> (0,2,0); translated by (1,2,3)
    // -> (1,4,3).
    const Transform t{{1.0, 2.0, 3.0}, {0.0, 0.0, 90.0}, {2.0, 1.0, 1.0}};
    expectVecNear(transformPoint(modelMatrix(t), {1.0, 0.0, 0.0}), {1.0, 4.0, 3.0}, 1e-15);
}

TEST(ModelMatrix, RotatesAboutXFirst) {
    // rotate_deg = (90, 90, 0): Rx(90) takes (0,1,0) to (0,0,1), then Ry(90) takes (0,0,1) to (1,0,0).
    // (The other order, Ry first, would leave (0,1,0) alone and then give (0,0,1).)
    const Transform t{{0.0, 0.0, 0.0}, {90.0, 90.0, 0.0}, {1.0, 1.0, 1.0}};
    expectVecNear(transformPoint(modelMatrix(t), {0.0, 1.0, 0.0}), {1.0, 0.0, 0.0}, 1e-15);
}

TEST(ModelMatrix, EqualsTheGlmComposition) {
    const Transform t{{0.5, -1.0, 2.0}, {10.0, -35.0, 70.0}, {1.5, 0.25, 3.0}};
    const glm::dmat4 I(1.0);
    const glm::dmat4 expected = glm::translate(I, t.translate) *
                                glm::rotate(I, glm::radians(70.0), Vec3{0.0, 0.0, 1.0}) *
                                glm::rotate(I, glm::radians(-35.0), Vec3{0.0, 1.0, 0.0}) *
                                glm::rotate(I, glm::radians(10.0), Vec3{1.0, 0.0, 0.0}) * glm::scale(I, t.scale);
    expectMatrixNear(modelMatrix(t), expected, 1e-15);
    expectMatrixNear(modelMatrix(Transform{}), I, 0.0);
}

TEST(ModelMatrix, RefusesNonFiniteValues) {
    expectRefused([] { modelMatrix(Transform{{0, 0, 0}, {0, 0, 0}, {1, std::nan(""), 1}}); }, "transform.scale");
    expectRefused([] { modelMatrix(Transform{{0, 0, INFINITY}, {0, 0, 0}, {1, 1, 1}}); }, "transform.translate");
}

TEST(NormalMatrix, NonUniformScaleKeepsNormalsPerpendicularToTangents) {
    // For every surface direction t perpendicular to n, the transformed normal N n must stay
    // perpendicular to the transformed tangent M t. mat3(M) itself fails this for non-uniform scale.
    const Transform t{{1.0, 2.0, 3.0}, {20.0, 40.0, -60.0}, {3.0, 0.5, 1.5}};
    const glm::dmat4 M = modelMatrix(t);
    const glm::dmat3 N = normalMatrix(M);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g;
    double worst_naive = 0.0;
    for (int i = 0; i < 200; ++i) {
        const Vec3 n = glm::normalize(Vec3{g(rng), g(rng), g(rng)});
        const Vec3 tangent = glm::normalize(glm::cross(n, Vec3{g(rng), g(rng), g(rng)}));
        const Vec3 transformed_tangent = glm::normalize(transformVector(M, tangent));
        EXPECT_NEAR(glm::dot(glm::normalize(N * n), transformed_tangent), 0.0, 1e-14);
        worst_naive = std::max(worst_naive, std::abs(glm::dot(glm::normalize(glm::dmat3(M) * n), transformed_tangent)));
    }
    EXPECT_GT(worst_naive, 0.1);  // the lecture's mat3(model) really is wrong here
}

TEST(NormalMatrix, IsExactlyTheInverseTransposeWhenInvertible) {
    for (const Transform& t : {Transform{{1, 2, 3}, {10, 20, 30}, {2, 0.5, 4}},
                               Transform{{0, 0, 0}, {0, 0, 0}, {-1, 1, 1}} /* mirror: det < 0, sign kept */,
                               Transform{{0, 0, 0}, {0, 0, 0}, {1e-5, 1e-5, 1e-5}} /* tiny but regular */}) {
        const glm::dmat4 M = modelMatrix(t);
        const glm::dmat3 expected = glm::transpose(glm::inverse(glm::dmat3(M)));
        expectMatrixNear(normalMatrix(M), expected, 0.0);
    }
}

TEST(NormalMatrix, SingularScaleStaysFiniteAndPointsOutOfTheFlattenedPlane) {
    // Scale x by 0 flattens the object into the plane x = 0 (then rotated 30 degrees about z): every
    // normal that had an x component must come out along the plane's normal, Rz(30) (1,0,0).
    const Transform t{{0.0, 0.0, 0.0}, {0.0, 0.0, 30.0}, {0.0, 1.0, 1.0}};
    const glm::dmat3 N = normalMatrix(modelMatrix(t));
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) EXPECT_TRUE(std::isfinite(N[col][row]));
    const double a = std::numbers::pi / 6.0;
    const Vec3 plane_normal{std::cos(a), std::sin(a), 0.0};
    for (const Vec3& n : {Vec3{1.0, 0.0, 0.0}, glm::normalize(Vec3{1.0, 1.0, 1.0}), glm::normalize(Vec3{1.0, -2.0, 0.5})}) {
        const Vec3 out = glm::normalize(N * n);
        EXPECT_NEAR(std::abs(glm::dot(out, plane_normal)), 1.0, 1e-14);
    }
    // A fully collapsed model gives the zero matrix (finite), not NaN.
    const glm::dmat3 zero = normalMatrix(modelMatrix(Transform{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}));
    expectMatrixNear(zero, glm::dmat3(0.0), 0.0);
}

// ---------------------------------------------------------------- view and projection

TEST(ViewProjection, MatchGlmInDouble) {
    Camera c;
    c.eye = {3.0, 2.0, 5.0};
    c.target = {0.5, -0.5, 0.0};
    c.up = {0.0, 1.0, 0.0};
    c.fov_deg = 50.0;
    c.near = 0.2;
    c.far = 80.0;
    expectMatrixNear(viewMatrix(c), glm::lookAt(c.eye, c.target, c.up), 0.0);
    expectMatrixNear(projectionMatrix(c, 4.0 / 3.0), glm::perspective(glm::radians(50.0), 4.0 / 3.0, 0.2, 80.0), 0.0);
    // The target lands on the view axis, in front of the camera (-z in eye space).
    const Vec3 target_in_eye = transformPoint(viewMatrix(c), c.target);
    expectVecNear(target_in_eye, {0.0, 0.0, -glm::length(c.eye - c.target)}, 1e-14);
}

// The framing rule (viewFovDeg): the horizontal half-angle's tangent is tan(fov / 2) times the aspect.
double tanHalfHorizontal(double fov_deg, double aspect) { return std::tan(fov_deg * std::numbers::pi / 360.0) * aspect; }

TEST(ViewFov, WithoutAComposedAspectTheVerticalFieldOfViewIsKeptAtEveryShape) {
    Camera c;
    c.fov_deg = 30.0;
    for (double aspect : {0.25, 1.0, 16.0 / 9.0, 4.0}) EXPECT_EQ(viewFovDeg(c, aspect), 30.0) << aspect;
    // And the projection is the plain perspective, bit for bit.
    expectMatrixNear(projectionMatrix(c, 0.5), glm::perspective(glm::radians(30.0), 0.5, c.near, c.far), 0.0);
}

TEST(ViewFov, ANarrowerViewKeepsTheComposedHorizontalExtentAndAWiderOneTheVerticalFieldOfView) {
    Camera c;
    c.fov_deg = 30.0;
    c.aspect = 16.0 / 9.0;
    // As wide as composed, or wider: fov_deg itself.
    EXPECT_EQ(viewFovDeg(c, 16.0 / 9.0), 30.0);
    EXPECT_EQ(viewFovDeg(c, 3.0), 30.0);
    // Narrower: the horizontal extent is that of the composed view, and the vertical one grows.
    for (double aspect : {1.0, 0.75, 9.0 / 16.0, 0.1}) {
        const double fov = viewFovDeg(c, aspect);
        EXPECT_GT(fov, 30.0) << aspect;
        EXPECT_LT(fov, 180.0) << aspect;
        EXPECT_NEAR(tanHalfHorizontal(fov, aspect), tanHalfHorizontal(30.0, 16.0 / 9.0), 1e-12) << aspect;
    }
    // A square view of a 16:9 composition: tan(v / 2) = tan(15 degrees) * 16 / 9.
    EXPECT_NEAR(viewFovDeg(c, 1.0), 2.0 * std::atan(std::tan(std::numbers::pi / 12.0) * 16.0 / 9.0) * 180.0 / std::numbers::pi, 1e-12);
    // The projection uses it: x scale = 1 / (aspect tan(v / 2)) is the composed view's.
    const glm::dmat4 square = projectionMatrix(c, 1.0);
    const glm::dmat4 composed = projectionMatrix(c, 16.0 / 9.0);
    EXPECT_NEAR(square[0][0], composed[0][0], 1e-12);
    EXPECT_LT(square[1][1], composed[1][1]);
}

TEST(ViewFov, ABadComposedAspectIsRefusedByName) {
    Camera c;
    for (double bad : {0.0, -1.0, std::nan(""), 1e300}) {
        c.aspect = bad;
        expectRefused([&] { viewFovDeg(c, 1.0); }, "camera.aspect");
        expectRefused([&] { projectionMatrix(c, 1.0); }, "camera.aspect");
    }
    c.aspect = 1.5;
    expectRefused([&] { viewFovDeg(c, 0.0); }, "aspect");
}

TEST(ViewProjection, RefuseDegenerateCameras) {
    Camera c;
    c.eye = c.target;
    expectRefused([&] { viewMatrix(c); }, "camera.eye");
    c = Camera{};
    c.up = {0.0, 0.0, 2.0};  // parallel to eye - target = (0,0,4)
    expectRefused([&] { viewMatrix(c); }, "camera.up");
    c.up = Vec3{0.0};
    expectRefused([&] { viewMatrix(c); }, "camera.up");
    c = Camera{};
    c.fov_deg = 0.0;
    expectRefused([&] { projectionMatrix(c, 1.0); }, "camera.fov_deg");
    c.fov_deg = 180.0;
    expectRefused([&] { projectionMatrix(c, 1.0); }, "camera.fov_deg");
    c = Camera{};
    expectRefused([&] { projectionMatrix(c, 0.0); }, "aspect");
    c.near = 0.0;
    expectRefused([&] { projectionMatrix(c, 1.0); }, "camera.near");
    c = Camera{};
    c.far = c.near;
    expectRefused([&] { projectionMatrix(c, 1.0); }, "camera.far");
}

// ---------------------------------------------------------------- orbit controls

TEST(Orbit, RoundTripThroughTheCamera) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (const Vec3& up : {Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 1.0}, Vec3{0.3, 2.0, -0.4}, Vec3{0.0, -1.0, 0.0}}) {
        for (int i = 0; i < 200; ++i) {
            Camera c;
            c.up = up;
            c.target = {u(rng), u(rng), u(rng)};
            c.eye = c.target + Vec3{u(rng), u(rng), u(rng)};
            c.fov_deg = 30.0 + i % 40;
            const Orbit o = orbitFromCamera(c);
            if (std::abs(o.pitch) >= kOrbitMaxPitch) continue;  // near a pole: clamped by contract
            const Camera back = cameraFromOrbit(o, c);
            expectVecNear(back.eye, c.eye, 1e-12, "eye");
            EXPECT_EQ(back.target, c.target);
            EXPECT_EQ(back.up, c.up);
            EXPECT_EQ(back.fov_deg, c.fov_deg);
            EXPECT_EQ(back.near, c.near);
            EXPECT_EQ(back.far, c.far);
            EXPECT_NEAR(o.distance, glm::length(c.eye - c.target), 1e-12);
        }
    }
}

TEST(Orbit, AnglesForTheDefaultCameraAndYUp) {
    // The default camera (eye (0,0,4), target 0, up +y) is yaw 0, pitch 0, distance 4. An eye at
    // (4,4,0) is yaw 90 degrees (towards +x), pitch 45 degrees, distance 4 sqrt2.
    const Orbit o = orbitFromCamera(Camera{});
    EXPECT_NEAR(o.yaw, 0.0, 1e-15);
    EXPECT_NEAR(o.pitch, 0.0, 1e-15);
    EXPECT_NEAR(o.distance, 4.0, 1e-15);
    Camera c;
    c.eye = {4.0, 4.0, 0.0};
    const Orbit side = orbitFromCamera(c);
    EXPECT_NEAR(side.yaw, std::numbers::pi / 2.0, 1e-15);
    EXPECT_NEAR(side.pitch, std::numbers::pi / 4.0, 1e-15);
    EXPECT_NEAR(side.distance, 4.0 * std::sqrt(2.0), 1e-14);
}

TEST(Orbit, DragTurnsAndClampsPitchShortOfThePoles) {
    const Orbit start = orbitFromCamera(Camera{});
    const Orbit turned = orbitDrag(start, 100.0, 0.0, 0.01);
    EXPECT_NEAR(turned.yaw, -1.0, 1e-15);  // yaw -= dx * radians_per_pixel
    EXPECT_EQ(turned.pitch, start.pitch);
    const Orbit up = orbitDrag(start, 0.0, 1e6, 0.01);
    EXPECT_EQ(up.pitch, kOrbitMaxPitch);
    const Orbit down = orbitDrag(start, 0.0, -1e6, 0.01);
    EXPECT_EQ(down.pitch, -kOrbitMaxPitch);
    EXPECT_LT(kOrbitMaxPitch, std::numbers::pi / 2.0);
    // At the clamp the camera is still a valid lookAt camera.
    const Camera top = cameraFromOrbit(up, Camera{});
    EXPECT_NO_THROW(viewMatrix(top));
    EXPECT_NEAR(glm::length(top.eye - top.target), start.distance, 1e-12);
    // Yaw wraps instead of growing without bound.
    const Orbit spun = orbitDrag(start, -1e5, 0.0, 0.01);
    EXPECT_LE(std::abs(spun.yaw), std::numbers::pi);
    EXPECT_NEAR(std::cos(spun.yaw), std::cos(1e3), 1e-9);
    // A camera sitting on the pole comes back with the clamped pitch.
    Camera pole;
    pole.eye = {0.0, 5.0, 0.0};
    EXPECT_EQ(orbitFromCamera(pole).pitch, kOrbitMaxPitch);
    expectRefused([&] { orbitDrag(start, std::nan(""), 0.0); }, "dx");
}

TEST(Orbit, ZoomScalesByPointNinePerStepWithinLimits) {
    Orbit o = orbitFromCamera(Camera{});  // distance 4
    EXPECT_NEAR(orbitZoom(o, 1.0).distance, 3.6, 1e-15);
    EXPECT_NEAR(orbitZoom(o, -2.0).distance, 4.0 / 0.81, 1e-14);
    EXPECT_EQ(orbitZoom(o, 1000.0).distance, 0.05);
    EXPECT_EQ(orbitZoom(o, -1000.0).distance, 1e4);
    EXPECT_EQ(orbitZoom(o, 10.0, 2.0, 3.0).distance, 2.0);  // 4 * 0.9^10 = 1.39 -> 2
    EXPECT_EQ(orbitZoom(o, 0.0, 2.0, 3.0).distance, 3.0);   // 4 is above the limit -> 3
    expectRefused([&] { orbitZoom(o, 1.0, 0.0, 1.0); }, "min_distance");
    expectRefused([&] { orbitZoom(o, 1.0, 2.0, 1.0); }, "max_distance");
    expectRefused([&] { orbitZoom(o, std::nan("")); }, "steps");
    o.distance = 0.0;
    expectRefused([&] { orbitZoom(o, 1.0); }, "orbit.distance");
}

TEST(Orbit, PanMovesTheTargetInTheViewPlaneAndKeepsItUnderTheCursor) {
    Camera base;
    base.eye = {3.0, 2.0, 4.0};
    base.target = {0.5, 0.0, -0.5};
    base.fov_deg = 45.0;
    const double width = 800.0, height = 600.0;
    const Orbit o = orbitFromCamera(base);
    const Orbit panned = orbitPan(o, 40.0, -25.0, height, base.fov_deg);
    const Vec3 moved = panned.target - o.target;
    const Vec3 view_direction = glm::normalize(base.target - base.eye);
    EXPECT_NEAR(glm::dot(moved, view_direction), 0.0, 1e-14);  // in the view plane
    EXPECT_GT(glm::length(moved), 0.0);
    EXPECT_EQ(panned.distance, o.distance);
    EXPECT_EQ(panned.yaw, o.yaw);
    EXPECT_EQ(panned.pitch, o.pitch);
    // The old target, seen through the panned camera, sits (40, -25) pixels away from the centre:
    // dx > 0 moved the scene right with the cursor, dy < 0 moved it up (window y grows downwards).
    const Camera after = cameraFromOrbit(panned, base);
    const glm::dvec4 clip =
        projectionMatrix(after, width / height) * viewMatrix(after) * glm::dvec4(o.target, 1.0);
    const double px = clip.x / clip.w * width / 2.0;
    const double py = -clip.y / clip.w * height / 2.0;  // window coordinates, y down
    EXPECT_NEAR(px, 40.0, 1e-9);
    EXPECT_NEAR(py, -25.0, 1e-9);
    expectRefused([&] { orbitPan(o, 1.0, 1.0, 0.0, 45.0); }, "viewport_height_px");
    expectRefused([&] { orbitPan(o, 1.0, 1.0, 600.0, 200.0); }, "fov_deg");
}

}  // namespace
}  // namespace shadelab
