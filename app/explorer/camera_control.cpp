#include "camera_control.h"

#include <cmath>
#include <stdexcept>

namespace shadelab::app {

void CameraControl::beginDrag(MouseButton button, double x, double y, const Camera& camera) {
    try {
        orbit_ = orbitFromCamera(camera);
    } catch (const std::invalid_argument&) {
        // A degenerate camera (the panel never produces one) has no orbit: ignore the gesture.
        gesture_ = CameraGesture::None;
        return;
    }
    gesture_ = button == MouseButton::Left ? CameraGesture::Orbit : CameraGesture::Pan;
    last_x_ = x;
    last_y_ = y;
}

bool CameraControl::dragTo(double x, double y, double viewport_width, double viewport_height, Camera& camera) {
    if (gesture_ == CameraGesture::None) return false;
    const double dx = x - last_x_;
    const double dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    if (dx == 0.0 && dy == 0.0) return false;
    // The orbit is accumulated across the gesture rather than re-derived from the camera each move,
    // so rounding in orbitFromCamera cannot make a long drag drift.
    Camera moved;
    try {
        if (gesture_ == CameraGesture::Orbit) {
            orbit_ = orbitDrag(orbit_, dx, dy);
        } else {
            const double height = viewport_height > 1.0 ? viewport_height : 1.0;
            const double width = viewport_width > 1.0 ? viewport_width : 1.0;
            orbit_ = orbitPan(orbit_, dx, dy, height, viewFovDeg(camera, width / height));
        }
        moved = cameraFromOrbit(orbit_, camera);
    } catch (const std::invalid_argument&) {
        return false;  // e.g. a non-finite cursor position: keep the camera as it is
    }
    if (moved == camera) return false;
    camera = moved;
    return true;
}

bool CameraControl::zoom(double steps, Camera& camera) {
    if (steps == 0.0 || !std::isfinite(steps)) return false;
    Camera moved;
    try {
        moved = cameraFromOrbit(orbitZoom(orbitFromCamera(camera), steps), camera);
    } catch (const std::invalid_argument&) {
        return false;  // degenerate camera: nothing to zoom
    }
    if (moved == camera) return false;
    camera = moved;
    return true;
}

}  // namespace shadelab::app
