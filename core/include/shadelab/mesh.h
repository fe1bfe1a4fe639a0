// mesh.h — CPU-side triangle meshes: the built-in shapes, OBJ loading and the flat-shading expansion.
//
// Contract: positions and normals are in object space; normals are unit length (or zero where a
// normal cannot be defined, e.g. at a degenerate face). Triangles are counter-clockwise seen from the
// outside. Every triangle records the polygon it came from, so flat shading can give each *polygon*
// (a quad of the sphere, a face of the cube) one normal and one colour.
#pragma once

#include "shadelab/scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;          // 3 per triangle
    std::vector<std::uint32_t> triangle_polygon; // polygon id of each triangle (size = indices/3)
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

// Built-in shapes, all centred at the origin and fitting the unit sphere (radius 1).
MeshData makeUvSphere(int stacks, int slices);
MeshData makeIcosphere(int subdivisions);
MeshData makeCube(int subdivisions);
MeshData makeTorus(int rings, int sides, double major_radius = 0.7, double minor_radius = 0.3);
MeshData makePlane(int subdivisions);  // the square [-1,1]^2 in the y = 0 plane, normal +y

// Limits for OBJ files (documented in docs/presets.md): larger files are refused with MeshError.
inline constexpr std::uintmax_t kMaxObjFileBytes = 256u * 1024u * 1024u;

// Loads an OBJ through tinyobjloader. Where the file has no normals, area-weighted vertex normals are
// computed. Throws MeshError naming the file and the problem (missing, empty, out-of-range index,
// non-finite coordinate, over the size limit).
MeshData loadObj(const std::filesystem::path& path);

// Builds the mesh a MeshDesc asks for. `obj_path` is the resolved path for MeshShape::Obj.
MeshData buildMesh(const MeshDesc& desc, const std::filesystem::path& resolved_obj = {});

// Area-weighted vertex normals from the faces (replaces existing normals).
void computeVertexNormals(MeshData& mesh);

// Flat expansion: every triangle gets its own three vertices carrying the polygon's area-weighted
// normal; `face_centroid` holds the polygon's centroid for each expanded vertex (where flat shading
// evaluates the lighting).
struct FlatMesh {
    MeshData mesh;                         // un-indexed (indices 0..n-1), normals = polygon normals
    std::vector<glm::vec3> face_centroid;  // one per vertex of `mesh`
};
FlatMesh expandFlat(const MeshData& mesh);

BoundingSphere boundingSphere(const MeshData& mesh);

}  // namespace shadelab
