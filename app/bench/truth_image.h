// truth_image.h — the benchmark's truth: the scene on the exact analytic surface, lit per pixel by the
// double-precision reference.
//
// For spheres and icospheres (the unit sphere in object space) every pixel centre casts a ray through
// the scene's camera (the same view and projection as the GL pipelines, pixel centres at +0.5), hits the
// exact surface transformed by the model matrix (so a non-uniform scale gives an exact ellipsoid), and is
// shaded with shadeColor at the exact position and normal. Tessellation error therefore shows up when a
// render is compared with it. Rows are top row first; alpha is 1 where the surface is hit, 0 elsewhere
// (background colour in RGB).
#pragma once

#include "shadelab/image.h"
#include "shadelab/scene.h"

namespace shadelab {

// True when the scene's mesh has an analytic truth (MeshShape::Sphere or MeshShape::Icosphere).
bool hasAnalyticTruth(const Scene& scene);

// Throws std::invalid_argument when !hasAnalyticTruth(scene).
Image renderTruthImage(const Scene& scene, int width, int height);

}  // namespace shadelab
