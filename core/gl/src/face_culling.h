// face_culling.h — when the back faces of a mesh can be skipped without changing a pixel.
//
// Skipping what a scene doesn't need, for geometry: llvmpipe sets up, bins and rasterises every
// triangle on the CPU (about 0.2-0.4 us each), and half of a closed mesh faces away from the eye. For a
// closed, outward-oriented mesh seen from outside, every ray from the eye that meets the surface meets
// a front face first (it enters the solid there), so the depth test already hides every back-face
// fragment: culling them (GL_CULL_FACE) leaves the image unchanged. The renderer draws planes and open
// OBJ meshes two-sided, as before.
#pragma once

#include "shadelab/mesh.h"
#include "shadelab/scene.h"

namespace shadelab::gl {

// True when the mesh is closed and oriented outward: after welding vertices with equal positions,
// every edge of a non-degenerate triangle is used exactly once in each direction, and the enclosed
// signed volume is positive (counter-clockwise seen from outside, as mesh.h requires).
bool isClosedOutward(const MeshData& mesh);

// True when no back face of a closed, outward mesh inside `world_sphere` can be visible from `camera`:
// the eye is outside the sphere and the near plane's rectangle (for `aspect` = width / height) does not
// reach into it, so the near plane cannot open the solid.
bool backFacesHidden(const BoundingSphere& world_sphere, const Camera& camera, double aspect);

}  // namespace shadelab::gl

namespace shadelab::gl {

// False when `world_sphere` lies wholly outside the view frustum of `camera` (for `aspect` = width /
// height): then no pixel of what it bounds can be drawn, and the object is left out. Conservative: a
// sphere that only touches the frustum, or any non-finite input, counts as inside.
bool sphereInFrustum(const BoundingSphere& world_sphere, const Camera& camera, double aspect);

}  // namespace shadelab::gl
