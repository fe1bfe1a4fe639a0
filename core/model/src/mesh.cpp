// mesh.cpp — the built-in shapes, area-weighted normals, the flat expansion and bounding spheres.
#include "shadelab/mesh.h"

#include "shadelab/std_compat.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>
#include <utility>

namespace shadelab {
namespace {

void requireSegments(const char* function, const char* argument, int value, int min_value) {
    if (value < min_value || value > kMaxShapeSegments) {
        throw MeshError(std::string(function) + ": " + argument + " must be in [" +
                        std::to_string(min_value) + ", " + std::to_string(kMaxShapeSegments) +
                        "], got " + std::to_string(value));
    }
}

std::uint32_t toIndex(std::size_t i) { return static_cast<std::uint32_t>(i); }

void addTriangle(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                 std::uint32_t polygon) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
    mesh.triangle_polygon.push_back(polygon);
}

// Two triangles of one quad share a polygon id; a, b, c, d are counter-clockwise seen from outside.
void addQuad(MeshData& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
             std::uint32_t polygon) {
    addTriangle(mesh, a, b, c, polygon);
    addTriangle(mesh, a, c, d, polygon);
}

// A grid of n x n quads spanning origin + s*u + t*v for s, t in [-1, 1], all with normal `normal`.
// The quads are counter-clockwise seen from the side cross(u, v) points to. `uv_of(position, s, t)`
// gives each vertex's texture coordinates.
template <typename UvOf>
void appendGrid(MeshData& mesh, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v, glm::vec3 normal,
                int n, std::uint32_t& next_polygon, UvOf uv_of) {
    const std::uint32_t base = toIndex(mesh.vertices.size());
    const auto row = static_cast<std::uint32_t>(n + 1);
    for (int j = 0; j <= n; ++j) {
        const double t = -1.0 + 2.0 * j / n;
        for (int i = 0; i <= n; ++i) {
            const double s = -1.0 + 2.0 * i / n;
            const glm::vec3 position(origin + s * u + t * v);
            mesh.vertices.push_back({position, normal, uv_of(position, s, t)});
        }
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(n); ++j) {
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
            const std::uint32_t a = base + j * row + i;
            addQuad(mesh, a, a + 1, a + 1 + row, a + row, next_polygon++);
        }
    }
}

glm::dvec3 positionOf(const MeshData& mesh, std::uint32_t index) {
    return glm::dvec3(mesh.vertices[index].position);
}

// Twice the triangle's area times its unit normal (zero for a degenerate triangle).
glm::dvec3 weightedNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::cross(b - a, c - a);
}

// Normalises in double; a vector too short to have a direction becomes (0,0,0) instead of NaN.
glm::vec3 unitOrZero(const glm::dvec3& v) {
    const double length = glm::length(v);
    if (!(length > 1e-300) || !std::isfinite(length)) return glm::vec3(0.0f);
    return glm::vec3(v / length);
}

void requireValidIndices(const MeshData& mesh, const char* function) {
    if (mesh.indices.size() % 3 != 0) {
        throw MeshError(std::string(function) + ": index count " +
                        std::to_string(mesh.indices.size()) + " is not a multiple of 3");
    }
    const std::size_t vertex_count = mesh.vertices.size();
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        if (mesh.indices[i] >= vertex_count) {
            throw MeshError(std::string(function) + ": index " + std::to_string(i) + " is " +
                            std::to_string(mesh.indices[i]) + ", but the mesh has " +
                            std::to_string(vertex_count) + " vertices");
        }
    }
}

}  // namespace

MeshData makeUvSphere(int stacks, int slices) {
    requireSegments("makeUvSphere", "stacks", stacks, 2);
    requireSegments("makeUvSphere", "slices", slices, 3);
    MeshData mesh;
    mesh.has_uvs = true;
    const auto columns = static_cast<std::uint32_t>(slices + 1);
    // One north-pole vertex per slice: the pole has no single u, so each fan triangle gets the u
    // at the middle of its slice.
    for (int j = 0; j < slices; ++j) {
        mesh.vertices.push_back({{0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
                                 {static_cast<float>((j + 0.5) / slices), 1.0f}});
    }
    // Rings 1..stacks-1 of slices + 1 vertices each; theta from the north pole, phi around +y. The
    // last column repeats the first one's position and normal exactly (not sin/cos of 2pi, which
    // differ in the last bits) and carries u = 1, so the seam's triangles interpolate u up to 1.
    for (int i = 1; i < stacks; ++i) {
        const double theta = std::numbers::pi * i / stacks;
        const auto v = static_cast<float>(1.0 - static_cast<double>(i) / stacks);
        const std::size_t first = mesh.vertices.size();
        for (int j = 0; j < slices; ++j) {
            const double phi = 2.0 * std::numbers::pi * j / slices;
            const glm::dvec3 p{std::sin(theta) * std::sin(phi), std::cos(theta),
                               std::sin(theta) * std::cos(phi)};
            // Analytic normal: on the unit sphere the normal is the position itself.
            mesh.vertices.push_back({glm::vec3(p), unitOrZero(p), {static_cast<float>(static_cast<double>(j) / slices), v}});
        }
        Vertex seam = mesh.vertices[first];
        seam.uv.x = 1.0f;
        mesh.vertices.push_back(seam);
    }
    const auto south_first = toIndex(mesh.vertices.size());
    for (int j = 0; j < slices; ++j) {
        mesh.vertices.push_back({{0.0f, -1.0f, 0.0f}, {0.0f, -1.0f, 0.0f},
                                 {static_cast<float>((j + 0.5) / slices), 0.0f}});
    }

    const auto ring = [slices, columns](int i, int j) {
        return static_cast<std::uint32_t>(slices) + static_cast<std::uint32_t>(i - 1) * columns +
               static_cast<std::uint32_t>(j);
    };
    std::uint32_t polygon = 0;
    // Going down (theta up) then east (phi up) is counter-clockwise seen from outside.
    for (int j = 0; j < slices; ++j) {
        addTriangle(mesh, static_cast<std::uint32_t>(j), ring(1, j), ring(1, j + 1), polygon++);
    }
    for (int i = 1; i + 1 < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            addQuad(mesh, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1), polygon++);
        }
    }
    for (int j = 0; j < slices; ++j) {
        addTriangle(mesh, ring(stacks - 1, j), south_first + static_cast<std::uint32_t>(j), ring(stacks - 1, j + 1),
                    polygon++);
    }
    return mesh;
}

namespace {

// u, v of a point on the unit sphere, as on the UV sphere: u = phi / 2pi in [0, 1) with phi
// = atan2(x, z), v = 1 - theta / pi with theta from +y.
glm::dvec2 sphereUv(const glm::dvec3& p) {
    double phi = std::atan2(p.x, p.z);
    if (phi < 0.0) phi += 2.0 * std::numbers::pi;
    const double u = phi / (2.0 * std::numbers::pi) + 0.0;  // + 0.0 turns -0 into +0
    return {u >= 1.0 ? 0.0 : u, 1.0 - std::acos(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi};
}

// A point on the y axis, where u is undefined.
bool onPole(const glm::dvec3& p) { return p.x == 0.0 && p.z == 0.0; }

}  // namespace

MeshData makeIcosphere(int subdivisions) {
    if (!kIcosphereDetailRange.contains(subdivisions)) {
        throw MeshError("makeIcosphere: subdivisions must be in [" +
                        std::to_string(kIcosphereDetailRange.min) + ", " +
                        std::to_string(kIcosphereDetailRange.max) + "], got " +
                        std::to_string(subdivisions));
    }
    // The icosahedron from the three golden rectangles; vertices are projected onto the unit sphere.
    const double g = std::numbers::phi;
    std::vector<glm::dvec3> points = {
        {-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
        {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1},
    };
    for (auto& p : points) p = glm::normalize(p);
    std::vector<std::array<std::uint32_t, 3>> faces = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1},
    };
    for (int level = 0; level < subdivisions; ++level) {
        // Each edge's midpoint is made once, so neighbouring triangles share it (no cracks).
        std::unordered_map<std::uint64_t, std::uint32_t> midpoint_of_edge;
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
            const auto [it, inserted] = midpoint_of_edge.try_emplace(key, toIndex(points.size()));
            if (inserted) points.push_back(glm::normalize(points[a] + points[b]));
            return it->second;
        };
        std::vector<std::array<std::uint32_t, 3>> finer;
        finer.reserve(faces.size() * 4);
        for (const auto& [a, b, c] : faces) {
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.push_back({a, ab, ca});
            finer.push_back({b, bc, ab});
            finer.push_back({c, ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    MeshData mesh;
    mesh.has_uvs = true;
    mesh.vertices.reserve(points.size());
    for (const auto& p : points) {
        mesh.vertices.push_back({glm::vec3(p), glm::vec3(p), glm::vec2(sphereUv(p))});
    }
    mesh.indices.reserve(faces.size() * 3);
    mesh.triangle_polygon.reserve(faces.size());
    // Seam vertices: the copy of vertex i with u + 1, made once and shared by the triangles that
    // need it. Copies keep the position and normal bit for bit, so lighting is unchanged.
    std::unordered_map<std::uint32_t, std::uint32_t> shifted_copy;
    const auto copyWithU = [&](std::uint32_t i, float u) {
        Vertex copy = mesh.vertices[i];
        copy.uv.x = u;
        mesh.vertices.push_back(copy);
        return toIndex(mesh.vertices.size() - 1);
    };
    std::uint32_t polygon = 0;
    for (const auto& face : faces) {
        std::array<std::uint32_t, 3> corner = face;
        std::array<bool, 3> pole{};
        double low = 2.0, high = -1.0;
        for (int k = 0; k < 3; ++k) {
            pole[k] = onPole(points[corner[k]]);
            if (pole[k]) continue;
            low = std::min(low, static_cast<double>(mesh.vertices[corner[k]].uv.x));
            high = std::max(high, static_cast<double>(mesh.vertices[corner[k]].uv.x));
        }
        // A triangle whose corners straddle u = 0 = 1 spans more than half the circle the short
        // way round; its corners on the small-u side move to u + 1.
        if (high - low > 0.5) {
            for (int k = 0; k < 3; ++k) {
                if (pole[k] || mesh.vertices[corner[k]].uv.x >= 0.5f) continue;
                const auto [it, inserted] = shifted_copy.try_emplace(corner[k], 0u);
                if (inserted) it->second = copyWithU(corner[k], mesh.vertices[corner[k]].uv.x + 1.0f);
                corner[k] = it->second;
            }
        }
        for (int k = 0; k < 3; ++k) {
            if (!pole[k]) continue;
            const float u1 = mesh.vertices[corner[(k + 1) % 3]].uv.x;
            const float u2 = mesh.vertices[corner[(k + 2) % 3]].uv.x;
            corner[k] = copyWithU(corner[k], 0.5f * (u1 + u2));
        }
        addTriangle(mesh, corner[0], corner[1], corner[2], polygon++);
    }
    return mesh;
}

MeshData makeCube(int subdivisions) {
    requireSegments("makeCube", "subdivisions", subdivisions, 1);
    // Half-edge 1/sqrt(3) puts the corners on the unit sphere, like the other shapes.
    const double half = 1.0 / std::sqrt(3.0);
    const std::array<glm::dvec3, 6> normals = {
        glm::dvec3{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    MeshData mesh;
    mesh.has_uvs = true;
    std::uint32_t polygon = 0;
    for (const auto& n : normals) {
        // Any u perpendicular to n; v = n x u makes u x v = n, so the grid faces outward.
        const glm::dvec3 u = std::abs(n.y) > 0.5 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
        const glm::dvec3 v = glm::cross(n, u);
        appendGrid(mesh, half * n, half * u, half * v, glm::vec3(n), subdivisions, polygon,
                   [](const glm::vec3&, double s, double t) {
                       return glm::vec2(static_cast<float>(0.5 * (s + 1.0)), static_cast<float>(0.5 * (t + 1.0)));
                   });
    }
    return mesh;
}

MeshData makeTorus(int rings, int sides, double major_radius, double minor_radius) {
    requireSegments("makeTorus", "rings", rings, 3);
    requireSegments("makeTorus", "sides", sides, 3);
    if (!std::isfinite(major_radius) || !std::isfinite(minor_radius) || !(minor_radius > 0.0) ||
        !(minor_radius < major_radius)) {
        throw MeshError("makeTorus: radii must satisfy 0 < minor_radius < major_radius, got major " +
                        std::to_string(major_radius) + ", minor " + std::to_string(minor_radius));
    }
    MeshData mesh;
    mesh.has_uvs = true;
    const auto columns = sides + 1;
    mesh.vertices.reserve(static_cast<std::size_t>(rings + 1) * static_cast<std::size_t>(columns));
    // phi goes around the y axis (ring), theta around the tube (side). Ring `rings` and side `sides`
    // repeat ring 0 and side 0 exactly (copied, not recomputed from 2pi) with u = 0 and v = 1: the
    // seams of the texture. u runs against phi, so the image is not mirrored seen from outside.
    for (int i = 0; i <= rings; ++i) {
        const double phi = 2.0 * std::numbers::pi * (i % rings) / rings;
        const auto u = static_cast<float>(1.0 - static_cast<double>(i) / rings);
        for (int j = 0; j <= sides; ++j) {
            const auto v = static_cast<float>(static_cast<double>(j) / sides);
            if (i == rings || j == sides) {
                Vertex copy = mesh.vertices[static_cast<std::size_t>((i % rings) * columns + (j % sides))];
                copy.uv = {u, v};
                mesh.vertices.push_back(copy);
                continue;
            }
            const double theta = 2.0 * std::numbers::pi * j / sides;
            const glm::dvec3 n{std::cos(theta) * std::cos(phi), std::sin(theta),
                               std::cos(theta) * std::sin(phi)};
            const glm::dvec3 centre{major_radius * std::cos(phi), 0.0, major_radius * std::sin(phi)};
            mesh.vertices.push_back({glm::vec3(centre + minor_radius * n), unitOrZero(n), {u, v}});
        }
    }
    const auto at = [columns](int i, int j) { return static_cast<std::uint32_t>(i * columns + j); };
    std::uint32_t polygon = 0;
    // d/dtheta x d/dphi points outward, so stepping theta first then phi is counter-clockwise.
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < sides; ++j) {
            addQuad(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), polygon++);
        }
    }
    return mesh;
}

MeshData makePlane(int subdivisions) {
    requireSegments("makePlane", "subdivisions", subdivisions, 1);
    MeshData mesh;
    std::uint32_t polygon = 0;
    // u = +z, v = +x: u x v = +y, so the quads are counter-clockwise seen from +y.
    mesh.has_uvs = true;
    // uv from x and z rather than from the grid's axes, so the image is upright seen from above
    // with -z ahead (the grid's own u axis runs along z).
    appendGrid(mesh, glm::dvec3(0.0), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::vec3(0, 1, 0),
               subdivisions, polygon, [](const glm::vec3& p, double, double) {
                   return glm::vec2(static_cast<float>(0.5 * (static_cast<double>(p.x) + 1.0)),
                                    static_cast<float>(0.5 * (1.0 - static_cast<double>(p.z))));
               });
    return mesh;
}

MeshData buildMesh(const MeshDesc& desc, const std::filesystem::path& resolved_obj) {
    if (desc.shape == MeshShape::Obj) {
        if (resolved_obj.empty() && desc.obj_path.empty()) {
            throw MeshError("mesh.obj: no OBJ path given");
        }
        return loadObj(resolved_obj.empty() ? std::filesystem::path(desc.obj_path) : resolved_obj);
    }
    const DetailRange range = detailRange(desc.shape);
    if (!range.contains(desc.detail)) {
        throw MeshError(std::string("mesh.detail: ") + toString(desc.shape) + " detail must be in [" +
                        std::to_string(range.min) + ", " + std::to_string(range.max) + "], got " +
                        std::to_string(desc.detail));
    }
    switch (desc.shape) {
        case MeshShape::Sphere: return makeUvSphere(desc.detail, 2 * desc.detail);
        case MeshShape::Icosphere: return makeIcosphere(desc.detail);
        case MeshShape::Cube: return makeCube(desc.detail);
        case MeshShape::Torus: return makeTorus(desc.detail, std::max(3, desc.detail / 2));
        case MeshShape::Plane: return makePlane(desc.detail);
        case MeshShape::Obj: break;
    }
    throw MeshError("mesh.shape: unknown shape " + std::to_string(static_cast<int>(desc.shape)));
}

std::string missingUvReason(const MeshData& mesh) {
    if (mesh.has_uvs) return {};
    // Polygon ids count up from 0 in every mesh that can lack uvs (OBJ files).
    const std::size_t polygons =
        mesh.triangle_polygon.empty() ? 0 : std::size_t{*std::max_element(mesh.triangle_polygon.begin(), mesh.triangle_polygon.end())} + 1;
    if (mesh.polygons_without_uvs == 0 || mesh.polygons_without_uvs >= polygons) {
        return "the mesh has no texture coordinates (no face has vt)";
    }
    return "the mesh has no texture coordinates: " + std::to_string(mesh.polygons_without_uvs) + " of " +
           std::to_string(polygons) + " faces have no vt (uvs are used only when every face has them)";
}

std::string mapUvRefusal(const MeshData& mesh) {
    const std::string reason = missingUvReason(mesh);
    return reason.empty() ? reason : "a texture map needs texture coordinates, and " + reason;
}

void computeVertexNormals(MeshData& mesh) {
    requireValidIndices(mesh, "computeVertexNormals");
    // Summing the unnormalised cross products weights each face by its area; a degenerate face adds 0.
    std::vector<glm::dvec3> sums(mesh.vertices.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::dvec3 w = weightedNormal(positionOf(mesh, a), positionOf(mesh, b), positionOf(mesh, c));
        sums[a] += w;
        sums[b] += w;
        sums[c] += w;
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) mesh.vertices[i].normal = unitOrZero(sums[i]);
}

FlatMesh expandFlat(const MeshData& mesh) {
    requireValidIndices(mesh, "expandFlat");
    const std::size_t triangle_count = mesh.triangleCount();
    if (mesh.triangle_polygon.size() != triangle_count) {
        throw MeshError("expandFlat: triangle_polygon has " +
                        std::to_string(mesh.triangle_polygon.size()) + " entries for " +
                        std::to_string(triangle_count) + " triangles");
    }
    // Polygon ids may be sparse (e.g. from an OBJ); map them to dense slots first.
    std::unordered_map<std::uint32_t, std::uint32_t> slot_of_polygon;
    slot_of_polygon.reserve(triangle_count);
    std::vector<std::uint32_t> slot_of_triangle(triangle_count);
    for (std::size_t t = 0; t < triangle_count; ++t) {
        const auto [it, inserted] =
            slot_of_polygon.try_emplace(mesh.triangle_polygon[t], toIndex(slot_of_polygon.size()));
        slot_of_triangle[t] = it->second;
    }
    struct PolygonSums {
        glm::dvec3 weighted_normal{0.0};   // sum of cross products (2 * area * unit normal)
        glm::dvec3 weighted_centroid{0.0}; // sum of (2 * area) * triangle centroid
        double double_area = 0.0;
        glm::dvec3 centroid_sum{0.0};      // fallback for zero-area polygons
        std::size_t triangles = 0;
    };
    std::vector<PolygonSums> sums(slot_of_polygon.size());
    for (std::size_t t = 0; t < triangle_count; ++t) {
        const glm::dvec3 a = positionOf(mesh, mesh.indices[3 * t]);
        const glm::dvec3 b = positionOf(mesh, mesh.indices[3 * t + 1]);
        const glm::dvec3 c = positionOf(mesh, mesh.indices[3 * t + 2]);
        const glm::dvec3 w = weightedNormal(a, b, c);
        const double double_area = glm::length(w);
        const glm::dvec3 centroid = (a + b + c) / 3.0;
        PolygonSums& s = sums[slot_of_triangle[t]];
        s.weighted_normal += w;
        s.weighted_centroid += double_area * centroid;
        s.double_area += double_area;
        s.centroid_sum += centroid;
        ++s.triangles;
    }
    std::vector<glm::vec3> polygon_normal(sums.size());
    std::vector<glm::vec3> polygon_centroid(sums.size());
    for (std::size_t p = 0; p < sums.size(); ++p) {
        const PolygonSums& s = sums[p];
        if (s.double_area > 0.0) {
            polygon_normal[p] = unitOrZero(s.weighted_normal);
            polygon_centroid[p] = glm::vec3(s.weighted_centroid / s.double_area);
        } else {
            polygon_normal[p] = glm::vec3(0.0f);
            polygon_centroid[p] = glm::vec3(s.centroid_sum / static_cast<double>(s.triangles));
        }
    }
    FlatMesh flat;
    flat.mesh.vertices.reserve(mesh.indices.size());
    flat.mesh.indices.reserve(mesh.indices.size());
    flat.face_centroid.reserve(mesh.indices.size());
    flat.mesh.triangle_polygon = mesh.triangle_polygon;
    flat.mesh.has_uvs = mesh.has_uvs;
    flat.mesh.polygons_without_uvs = mesh.polygons_without_uvs;
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const std::uint32_t slot = slot_of_triangle[i / 3];
        const Vertex& source = mesh.vertices[mesh.indices[i]];
        flat.mesh.vertices.push_back({source.position, polygon_normal[slot], source.uv});
        flat.mesh.indices.push_back(toIndex(i));
        flat.face_centroid.push_back(polygon_centroid[slot]);
    }
    return flat;
}

BoundingSphere boundingSphere(const MeshData& mesh) {
    BoundingSphere sphere;
    if (mesh.vertices.empty()) return sphere;
    glm::dvec3 low(std::numeric_limits<double>::infinity());
    glm::dvec3 high(-std::numeric_limits<double>::infinity());
    for (const Vertex& v : mesh.vertices) {
        low = glm::min(low, glm::dvec3(v.position));
        high = glm::max(high, glm::dvec3(v.position));
    }
    sphere.center = 0.5 * (low + high);
    for (const Vertex& v : mesh.vertices) {
        sphere.radius = std::max(sphere.radius, glm::length(glm::dvec3(v.position) - sphere.center));
    }
    return sphere;
}

std::vector<MeshEdge> polygonEdges(const MeshData& mesh) {
    // Each undirected edge with the triangles that use it. Two triangles of one polygon sharing an
    // edge make it an inner diagonal.
    struct Uses {
        std::uint32_t first = 0;
        std::int64_t second = -1;
        int count = 0;
    };
    // Seam copies (same position and normal bits, another uv) map to the first vertex like them.
    std::map<std::array<std::uint32_t, 6>, std::uint32_t> first_like;
    std::vector<std::uint32_t> canonical(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        const std::array<std::uint32_t, 6> key = {
            std_compat::bitCast<std::uint32_t>(v.position.x), std_compat::bitCast<std::uint32_t>(v.position.y),
            std_compat::bitCast<std::uint32_t>(v.position.z), std_compat::bitCast<std::uint32_t>(v.normal.x),
            std_compat::bitCast<std::uint32_t>(v.normal.y),   std_compat::bitCast<std::uint32_t>(v.normal.z)};
        canonical[i] = first_like.try_emplace(key, toIndex(i)).first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, Uses> uses;
    const std::size_t triangles = mesh.triangleCount();
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = canonical.at(mesh.indices[3 * t + k]);
            std::uint32_t b = canonical.at(mesh.indices[3 * t + (k + 1) % 3]);
            if (a == b) continue;
            if (a > b) std::swap(a, b);
            Uses& u = uses[{a, b}];
            if (u.count == 0) u.first = static_cast<std::uint32_t>(t);
            else if (u.count == 1) u.second = static_cast<std::int64_t>(t);
            ++u.count;
        }
    }
    const auto polygonOf = [&](std::size_t t) {
        return t < mesh.triangle_polygon.size() ? mesh.triangle_polygon[t] : static_cast<std::uint32_t>(t);
    };
    std::vector<MeshEdge> edges;
    edges.reserve(uses.size());
    for (const auto& entry : uses) {
        const Uses& u = entry.second;
        const bool inner_diagonal = u.count == 2 && polygonOf(u.first) == polygonOf(static_cast<std::size_t>(u.second));
        if (inner_diagonal) continue;
        edges.push_back({entry.first.first, entry.first.second, u.first, u.count == 2 ? u.second : -1});
    }
    return edges;
}

}  // namespace shadelab
