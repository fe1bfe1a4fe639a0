// mesh.h — CPU-side triangle meshes: the built-in shapes, OBJ loading and the flat-shading expansion.
//
// Contract: positions and normals are in object space; normals are unit length (or zero where a
// normal cannot be defined, e.g. at a degenerate face). Triangles are counter-clockwise seen from the
// outside. Every triangle records the polygon it came from, so flat shading can give each *polygon*
// (a quad of the sphere, a face of the cube) one normal and one colour.
//
// Texture coordinates (uv) follow OpenGL's convention: (0,0) is the bottom-left of the image, u grows
// to the right and v upwards, and a texture repeats with period 1. Where a surface closes on itself
// (the sphere's and torus's seam, the icosphere's meridian) the seam's vertices are duplicated, one
// copy with u = 0 and one with u = 1 (same position, same normal), so no triangle interpolates uv
// across the wrap. docs/textures.md gives each shape's mapping.
#pragma once

#include "shadelab/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};
    glm::vec2 uv{0.0f};  // texture coordinates; (0,0) when the mesh has none (MeshData::has_uvs)
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;          // 3 per triangle
    std::vector<std::uint32_t> triangle_polygon; // polygon id of each triangle (size = indices/3)
    // Whether every vertex carries real texture coordinates: true for every built-in shape; for an
    // OBJ only when every face corner has a vt index. `polygons_without_uvs` counts the OBJ faces
    // without vt (0 when has_uvs), so a caller refusing a texture on this mesh can say why.
    bool has_uvs = false;
    std::size_t polygons_without_uvs = 0;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Bounding sphere in object space (centre and radius), used by light culling and the camera reset.
struct BoundingSphere {
    glm::dvec3 center{0.0};
    double radius = 0.0;
};

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Valid range of MeshDesc::detail per built-in shape (inclusive). One definition shared by buildMesh
// and the preset validator; docs/presets.md quotes the same numbers.
struct DetailRange {
    int min;
    int max;
    constexpr bool contains(int detail) const { return detail >= min && detail <= max; }
};
inline constexpr DetailRange kSphereDetailRange{3, 512};     // stacks = detail, slices = 2*detail
inline constexpr DetailRange kIcosphereDetailRange{0, 7};    // subdivision level
inline constexpr DetailRange kTorusDetailRange{3, 512};      // rings = detail, sides = max(3, detail/2)
inline constexpr DetailRange kCubeDetailRange{1, 256};       // subdivisions per edge
inline constexpr DetailRange kPlaneDetailRange{1, 256};      // subdivisions per edge
// The range for `shape`; MeshShape::Obj ignores `detail`, so every int is accepted for it.
constexpr DetailRange detailRange(MeshShape shape) {
    switch (shape) {
        case MeshShape::Sphere: return kSphereDetailRange;
        case MeshShape::Icosphere: return kIcosphereDetailRange;
        case MeshShape::Cube: return kCubeDetailRange;
        case MeshShape::Torus: return kTorusDetailRange;
        case MeshShape::Plane: return kPlaneDetailRange;
        case MeshShape::Obj: break;
    }
    return {std::numeric_limits<int>::min(), std::numeric_limits<int>::max()};
}

// Built-in shapes, all centred at the origin and lying inside the unit sphere (radius 1), except the
// plane, which is the square [-1,1]^2. Polygon ids: a UV-sphere or torus quad, a small square of a
// cube face or of the plane is one polygon (two triangles); every sphere pole triangle and every
// icosphere triangle is its own polygon. Bad arguments throw MeshError naming the argument; every
// segment count is at most kMaxShapeSegments (which keeps the index buffer and memory bounded).
// Every shape has uvs (has_uvs = true).
//   makeUvSphere: stacks >= 2 (latitude bands), slices >= 3; unit normals = positions. Rings of
//                 slices + 1 vertices (the last repeats the first with u = 1); each pole triangle
//                 has its own pole vertex (u at the middle of its slice). u = phi / 2pi with phi
//                 around +y from +z towards +x (counter-clockwise seen from above); v = 1 at the north pole (+y), 0 at the south.
//   makeIcosphere: subdivisions 0..7 (20 * 4^s triangles) of the icosahedron, projected on the sphere;
//                 u, v as on the UV sphere, computed from the position. Vertices of triangles that
//                 cross the seam (u = 0 = 1 at +z) get a copy with u + 1 (so u reaches past 1 by
//                 less than one triangle's width there: seamless with repeat wrapping); a vertex on
//                 a pole gets one copy per triangle, with the mean u of the triangle's other two
//                 corners (the original pole vertex stays in the array, unused).
//   makeCube:     the cube with its corners on the unit sphere (half-edge 1/sqrt(3)); each face is a
//                 subdivisions x subdivisions grid with its own vertices (24 vertices at 1), uv 0..1
//                 per face, unmirrored seen from outside.
//   makeTorus:    around the y axis; rings around the axis >= 3, sides around the tube >= 3,
//                 0 < minor_radius < major_radius. (rings + 1) x (sides + 1) vertices: u from 0 to 1
//                 around the y axis, counter-clockwise seen from above (+y), starting at +x;
//                 v = theta / 2pi around the tube (0 on the outer equator, rising over the top).
//   makePlane:    y = 0, normal +y, counter-clockwise seen from +y; u = (x + 1) / 2, v = (1 - z) / 2,
//                 so seen from above with -z ahead the image is upright.
inline constexpr int kMaxShapeSegments = 1024;
MeshData makeUvSphere(int stacks, int slices);
MeshData makeIcosphere(int subdivisions);
MeshData makeCube(int subdivisions);
MeshData makeTorus(int rings, int sides, double major_radius = 0.7, double minor_radius = 0.3);
MeshData makePlane(int subdivisions);  // the square [-1,1]^2 in the y = 0 plane, normal +y

// Limits for OBJ files (documented in docs/presets.md): larger files are refused with MeshError.
inline constexpr std::uintmax_t kMaxObjFileBytes = 256u * 1024u * 1024u;

// Loads an OBJ through tinyobjloader. Polygons are triangulated (ear clipping in the polygon's plane)
// and every original face keeps one polygon id. File normals are used when every face has them;
// otherwise area-weighted vertex normals are computed per file position (a vertex split only for
// its uv keeps the normal of the whole position). Texture coordinates come from the vt lines
// (u, v; a third number w is ignored) and are kept only when every face corner has one (has_uvs);
// in a file where only some faces have vt, no face has uvs and polygons_without_uvs counts the
// faces without. Vertices are shared where they repeat the same (position, normal, texture
// coordinate) triple of the file. Throws MeshError naming the file and the problem
// (missing, empty, no faces, malformed line, out-of-range vertex, normal or vt index, non-finite
// coordinate, over the size limit — checked before the file is read), with the line where one is.
MeshData loadObj(const std::filesystem::path& path);
// The same with another size limit (tests use a small one).
MeshData loadObj(const std::filesystem::path& path, std::uintmax_t max_bytes);

// Builds the mesh a MeshDesc asks for. `resolved_obj` is the resolved path for MeshShape::Obj (when
// empty, desc.obj_path is used as is). A detail outside detailRange(desc.shape) throws MeshError
// naming the shape, the range and the value.
MeshData buildMesh(const MeshDesc& desc, const std::filesystem::path& resolved_obj = {});

// Why `mesh` cannot carry a texture map, for the message that refuses one: empty when it has uvs,
// else e.g. "the mesh has no texture coordinates: 3 of 12 faces have no vt (uvs are used only when
// every face has them)" or "the mesh has no texture coordinates (no face has vt)".
std::string missingUvReason(const MeshData& mesh);
// The whole refusal of a texture map on `mesh`, as the preset loader and the explorer give it after
// the map's field path: "a texture map needs texture coordinates, and " + missingUvReason(mesh).
// Empty when the mesh has uvs.
std::string mapUvRefusal(const MeshData& mesh);

// Area-weighted vertex normals from the faces (replaces existing normals): the sum of the incident
// triangles' unnormalised cross products, normalised; (0,0,0) where that sum is zero.
void computeVertexNormals(MeshData& mesh);

// Flat expansion: every triangle gets its own three vertices carrying the polygon's area-weighted
// normal; `face_centroid` holds the polygon's centroid for each expanded vertex (where flat shading
// evaluates the lighting): the area-weighted mean of its triangles' centroids. A zero-area polygon
// gets normal (0,0,0) and the plain mean of its triangles' centroids. Each expanded vertex keeps its
// uv (textures are sampled per pixel also in flat shading); triangle_polygon and has_uvs are kept.
// Throws MeshError if an index is out of range or triangle_polygon has the wrong size.
struct FlatMesh {
    MeshData mesh;                         // un-indexed (indices 0..n-1), normals = polygon normals
    std::vector<glm::vec3> face_centroid;  // one per vertex of `mesh`
};
FlatMesh expandFlat(const MeshData& mesh);

// The edges a wireframe draws: every polygon boundary edge (the diagonal that splits a quad into two
// triangles is left out, as flat shading shows polygons, not triangles), each once, with the one or
// two triangles on either side. Vertices with the same position and the same normal (copies made
// only for their uv at a texture seam) count as one: an edge along a seam is one edge with a
// triangle on each side, and a, b name the lowest-numbered such copy. Vertex indices are into
// mesh.vertices; a degenerate triangle's collapsed edge (a == b) is left out. Sorted by (a, b), a < b.
struct MeshEdge {
    std::uint32_t a = 0, b = 0;   // vertex indices
    std::uint32_t triangle0 = 0;  // a triangle with this edge
    std::int64_t triangle1 = -1;  // the triangle on the other side; -1 at an open border
};
std::vector<MeshEdge> polygonEdges(const MeshData& mesh);

// Conservative bounding sphere: centre of the axis-aligned box of the vertices, radius the largest
// distance from it. An empty mesh gives centre 0, radius 0.
BoundingSphere boundingSphere(const MeshData& mesh);

}  // namespace shadelab
