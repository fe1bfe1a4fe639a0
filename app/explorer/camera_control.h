// camera_control.h — mouse gestures on the viewport turned into camera moves (no GLFW, no ImGui).
//
// The explorer feeds it window-space mouse positions (screen coordinates, origin top-left, the unit
// GLFW reports cursor positions in — not framebuffer pixels, so HiDPI needs no special case). The
// orbit maths itself is the core's (camera.h: orbitDrag, orbitPan, orbitZoom, cameraFromOrbit); this
// class only decides which gesture is in progress and passes the deltas on.
//
//   left drag            orbit around the target
//   right / middle drag  pan the target in the view plane
//   wheel                zoom (distance *= 0.9 per step)
#pragma once

#include "shadelab/camera.h"
#include "shadelab/scene.h"

namespace shadelab::app {

enum class MouseButton { Left, Right, Middle };
enum class CameraGesture { None, Orbit, Pan };

class CameraControl {
public:
    // Starts a gesture at (x, y): left button orbits, right or middle pans. The orbit is taken from
    // `camera` now, so edits made in the panel since the last gesture are respected.
    void beginDrag(MouseButton button, double x, double y, const Camera& camera);
    // Moves the gesture in progress to (x, y) and writes the new camera. The viewport's size (in the
    // same units as x, y) scales panning so the target follows the cursor, with the vertical field of
    // view the viewport's shape gives (viewFovDeg, camera.h). Returns true when `camera` changed.
    bool dragTo(double x, double y, double viewport_width, double viewport_height, Camera& camera);
    // Ends the gesture (any button release).
    void endDrag() { gesture_ = CameraGesture::None; }
    CameraGesture gesture() const { return gesture_; }

    // Wheel: positive steps zoom in. Returns true when `camera` changed.
    static bool zoom(double steps, Camera& camera);

private:
    CameraGesture gesture_ = CameraGesture::None;
    double last_x_ = 0.0;
    double last_y_ = 0.0;
    Orbit orbit_{};
};

}  // namespace shadelab::app
