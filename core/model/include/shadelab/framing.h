// framing.h — pointing the camera at a bounding sphere (the explorer's Frame selection / Frame scene).
#pragma once

#include "shadelab/mesh.h"
#include "shadelab/scene.h"

namespace shadelab {

// The share of the view's smaller side a framed sphere's outline spans (its diameter on screen).
inline constexpr double kFrameFill = 0.8;

// `camera` moved so that it looks at `sphere`: the target becomes the sphere's centre, the view
// direction (target - eye) and up are kept, and the distance is chosen so that the sphere's outline,
// seen from straight on, spans `fill` of the smaller side of a view of `aspect` = width / height: with
// t the tangent of the smaller half-angle, distance = r * sqrt(1 + 1 / (fill * t)^2). near and far are
// widened only as needed to keep the whole sphere between them (near <= (distance - r) / 2, far >=
// 2 (distance + r)). A sphere of radius <= 0 keeps the distance and only moves the target.
// Throws std::invalid_argument for fill outside (0, 1), aspect <= 0 or a degenerate camera.
Camera frameSphere(const Camera& camera, const BoundingSphere& sphere, double aspect, double fill = kFrameFill);

}  // namespace shadelab
