// truth_image.h — the benchmark's truth: the scene on the exact analytic surface, lit per pixel by the
// double-precision reference.
//
// For spheres and icospheres (the unit sphere in object space) every pixel centre casts a ray through
// the scene's camera (the same view and projection as the GL pipelines, pixel centres at +0.5), hits the
// exact surface transformed by the model matrix (so a non-uniform scale gives an exact ellipsoid), and is
// shaded with shadeColor at the exact position and normal. Tessellation error therefore shows up when a
// render is compared with it. Rows are top row first; alpha is 1 where the surface is hit, 0 elsewhere
// (background colour in RGB).
// Texture maps are applied at the exact point's UV-sphere uv (u around +y from +z, v from pole to pole)
// with materialAt, without derivatives: every filter's truth is the map at level 0 (bilinear for
// linear and trilinear maps, the texel itself for nearest ones), so a trilinear render's error includes
// what its mipmaps average away.
#pragma once

#include "shadelab/image.h"
#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

namespace shadelab {

// True when the scene's mesh has an analytic truth (MeshShape::Sphere or MeshShape::Icosphere).
bool hasAnalyticTruth(const Scene& scene);

// Throws std::invalid_argument when !hasAnalyticTruth(scene), TextureError for a map that cannot be
// read (`resolved.texture_dir`: where relative map files are found).
Image renderTruthImage(const Scene& scene, int width, int height, const ResolvedObjs& resolved = {});

}  // namespace shadelab
