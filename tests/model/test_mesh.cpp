// test_mesh.cpp — built-in shapes, area-weighted normals, the flat expansion and the OBJ loader.
#include "shadelab/mesh.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unistd.h>
#include <utility>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kObjDir = fs::path(SHADELAB_TEST_DATA_DIR) / "obj";

glm::dvec3 pos(const MeshData& m, std::uint32_t i) { return glm::dvec3(m.vertices[i].position); }
glm::dvec3 nrm(const MeshData& m, std::uint32_t i) { return glm::dvec3(m.vertices[i].normal); }

glm::dvec3 triangleCross(const MeshData& m, std::size_t t) {
    const glm::dvec3 a = pos(m, m.indices[3 * t]), b = pos(m, m.indices[3 * t + 1]), c = pos(m, m.indices[3 * t + 2]);
    return glm::cross(b - a, c - a);
}

void expectWellFormed(const MeshData& m) {
    ASSERT_EQ(m.indices.size() % 3, 0u);
    ASSERT_EQ(m.triangle_polygon.size(), m.triangleCount());
    for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
}

void expectUnitNormals(const MeshData& m) {
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        ASSERT_NEAR(glm::length(nrm(m, static_cast<std::uint32_t>(i))), 1.0, 1e-5) << "vertex " << i;
    }
}

// Counter-clockwise winding: each triangle's geometric normal agrees with its vertex normals.
void expectWindingMatchesNormals(const MeshData& m) {
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::dvec3 n = nrm(m, m.indices[3 * t]) + nrm(m, m.indices[3 * t + 1]) + nrm(m, m.indices[3 * t + 2]);
        ASSERT_GT(glm::dot(triangleCross(m, t), n), 0.0) << "triangle " << t;
    }
}

// Each vertex's index, or that of the first vertex at the same position: seam copies (made for
// their uv only) count as one point of the surface.
std::vector<std::uint32_t> weldedByPosition(const MeshData& m) {
    std::map<std::tuple<float, float, float>, std::uint32_t> first;
    std::vector<std::uint32_t> welded(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec3& p = m.vertices[i].position;
        welded[i] = first.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(i)).first->second;
    }
    return welded;
}

std::size_t distinctPositions(const MeshData& m) {
    std::set<std::tuple<float, float, float>> distinct;
    for (const Vertex& v : m.vertices) distinct.insert({v.position.x, v.position.y, v.position.z});
    return distinct.size();
}

// A closed, consistently wound surface: every directed edge (between positions, so across texture
// seams too) appears once and its reverse once.
void expectClosedConsistentSurface(const MeshData& m) {
    const std::vector<std::uint32_t> welded = weldedByPosition(m);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            ++directed[{welded[m.indices[3 * t + k]], welded[m.indices[3 * t + (k + 1) % 3]]}];
        }
    }
    for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u)
            << "edge " << edge.first << "-" << edge.second << " has no opposite";
    }
}

MeshDesc shapeDesc(MeshShape shape, int detail) {
    MeshDesc desc;
    desc.shape = shape;
    desc.detail = detail;
    return desc;
}

std::map<std::uint32_t, int> trianglesPerPolygon(const MeshData& m) {
    std::map<std::uint32_t, int> count;
    for (std::uint32_t p : m.triangle_polygon) ++count[p];
    return count;
}

int sharedVertices(const MeshData& m, std::size_t t0, std::size_t t1) {
    int shared = 0;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) shared += m.indices[3 * t0 + a] == m.indices[3 * t1 + b] ? 1 : 0;
    }
    return shared;
}

// Each polygon of two triangles is a quad: its two triangles share an edge.
void expectQuadPolygonsShareAnEdge(const MeshData& m) {
    std::map<std::uint32_t, std::vector<std::size_t>> triangles;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) triangles[m.triangle_polygon[t]].push_back(t);
    for (const auto& [polygon, list] : triangles) {
        if (list.size() == 2) {
            ASSERT_EQ(sharedVertices(m, list[0], list[1]), 2) << "polygon " << polygon;
        }
    }
}

std::string messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const MeshError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no MeshError thrown";
    return {};
}

// ---------------------------------------------------------------------------------------------
// UV sphere

TEST(UvSphere, VertexAndTriangleCountsFollowTheTopology) {
    const int stacks = 5, slices = 7;
    const MeshData m = makeUvSphere(stacks, slices);
    expectWellFormed(m);
    // A pole vertex per pole triangle, and a seam column repeating the first in every ring.
    EXPECT_EQ(m.vertices.size(), 2u * slices + (stacks - 1u) * (slices + 1u));
    EXPECT_EQ(distinctPositions(m), 2u + (stacks - 1u) * slices);
    EXPECT_EQ(m.triangleCount(), 2u * slices + 2u * slices * (stacks - 2u)); // fans + quads
}

TEST(UvSphere, NormalsAreUnitAndPointOutward) {
    const MeshData m = makeUvSphere(6, 12);
    expectUnitNormals(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(v.normal, v.position), 0.99f);  // analytic normal = position
    }
}

TEST(UvSphere, WindingIsCounterClockwiseAndSurfaceClosed) {
    const MeshData m = makeUvSphere(4, 9);
    expectWindingMatchesNormals(m);
    expectClosedConsistentSurface(m);
}

TEST(UvSphere, QuadsAreOnePolygonAndPoleTrianglesTheirOwn) {
    const int stacks = 6, slices = 8;
    const MeshData m = makeUvSphere(stacks, slices);
    const auto per_polygon = trianglesPerPolygon(m);
    int single = 0, pairs = 0;
    for (const auto& [polygon, count] : per_polygon) {
        ASSERT_TRUE(count == 1 || count == 2) << "polygon " << polygon << " has " << count << " triangles";
        (count == 1 ? single : pairs) += 1;
    }
    EXPECT_EQ(single, 2 * slices);                 // the two pole fans
    EXPECT_EQ(pairs, slices * (stacks - 2));       // the quads between
    expectQuadPolygonsShareAnEdge(m);
    // Pole triangles touch a pole vertex (|y| = 1); quad triangles never do.
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        bool touches_pole = false;
        for (int k = 0; k < 3; ++k) touches_pole |= std::abs(pos(m, m.indices[3 * t + k]).y) > 1.0 - 1e-6;
        EXPECT_EQ(touches_pole, per_polygon.at(m.triangle_polygon[t]) == 1) << "triangle " << t;
    }
}

TEST(UvSphere, RefusesTooFewSegments) {
    EXPECT_NE(messageOf([] { makeUvSphere(1, 8); }).find("stacks"), std::string::npos);
    EXPECT_NE(messageOf([] { makeUvSphere(4, 2); }).find("slices"), std::string::npos);
    EXPECT_NE(messageOf([] { makeUvSphere(4, kMaxShapeSegments + 1); }).find("slices"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Icosphere

TEST(Icosphere, CountsQuadrupleWithEachSubdivision) {
    for (int s = 0; s <= 3; ++s) {
        const MeshData m = makeIcosphere(s);
        expectWellFormed(m);
        const std::size_t faces = 20u << (2 * s);
        EXPECT_EQ(m.triangleCount(), faces) << "subdivisions " << s;
        // Closed genus-0 surface: V - E + F = 2 with E = 3F/2, counting seam copies once.
        EXPECT_EQ(distinctPositions(m), 2u + faces / 2u) << "subdivisions " << s;
        EXPECT_GT(m.vertices.size(), 2u + faces / 2u) << "the seam's vertices are duplicated";
        EXPECT_EQ(trianglesPerPolygon(m).size(), faces) << "each triangle is its own polygon";
    }
}

TEST(Icosphere, NormalsAreUnitOutwardAndWindingConsistent) {
    const MeshData m = makeIcosphere(2);
    expectUnitNormals(m);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(v.normal, v.position), 0.99f);
    }
    expectWindingMatchesNormals(m);
    expectClosedConsistentSurface(m);
}

TEST(Icosphere, RefusesLevelsOutsideItsRange) {
    EXPECT_NE(messageOf([] { makeIcosphere(-1); }).find("-1"), std::string::npos);
    EXPECT_NE(messageOf([] { makeIcosphere(kIcosphereDetailRange.max + 1); }).find("subdivisions"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Cube

TEST(Cube, HasOwnVerticesPerFaceAndOnePolygonPerSmallQuad) {
    for (int n : {1, 3}) {
        const MeshData m = makeCube(n);
        expectWellFormed(m);
        EXPECT_EQ(m.vertices.size(), 6u * (n + 1u) * (n + 1u)) << "n = " << n;
        EXPECT_EQ(m.triangleCount(), 12u * n * n) << "n = " << n;
        const auto per_polygon = trianglesPerPolygon(m);
        EXPECT_EQ(per_polygon.size(), 6u * n * n) << "n = " << n;
        for (const auto& [polygon, count] : per_polygon) EXPECT_EQ(count, 2) << "polygon " << polygon;
        expectQuadPolygonsShareAnEdge(m);
    }
    EXPECT_EQ(makeCube(1).vertices.size(), 24u);
}

TEST(Cube, FaceNormalsAreAxesAndPointOutward) {
    const MeshData m = makeCube(2);
    expectUnitNormals(m);
    std::set<std::tuple<float, float, float>> distinct;
    const double half = 1.0 / std::sqrt(3.0);
    for (const Vertex& v : m.vertices) {
        distinct.insert({v.normal.x, v.normal.y, v.normal.z});
        // Each vertex lies on the face plane its normal names.
        EXPECT_NEAR(glm::dot(glm::dvec3(v.position), glm::dvec3(v.normal)), half, 1e-6);
        EXPECT_LE(glm::length(v.position), 1.0f + 1e-6f);  // inside the unit sphere
    }
    EXPECT_EQ(distinct.size(), 6u);
    expectWindingMatchesNormals(m);
    EXPECT_NEAR(boundingSphere(m).radius, 1.0, 1e-6);  // corners on the unit sphere
}

// ---------------------------------------------------------------------------------------------
// Torus

TEST(Torus, CountsNormalsAndWinding) {
    const int rings = 12, sides = 6;
    const double major = 0.7, minor = 0.3;
    const MeshData m = makeTorus(rings, sides, major, minor);
    expectWellFormed(m);
    EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>((rings + 1) * (sides + 1)));
    EXPECT_EQ(distinctPositions(m), static_cast<std::size_t>(rings * sides));
    EXPECT_EQ(m.triangleCount(), 2u * rings * sides);
    EXPECT_EQ(trianglesPerPolygon(m).size(), static_cast<std::size_t>(rings * sides));
    expectUnitNormals(m);
    for (const Vertex& v : m.vertices) {
        // Outward: away from the nearest point of the tube's centre circle, at distance minor.
        const glm::dvec3 p(v.position);
        const glm::dvec3 centre = major * glm::normalize(glm::dvec3(p.x, 0.0, p.z));
        EXPECT_NEAR(glm::length(p - centre), minor, 1e-6);
        EXPECT_GT(glm::dot(glm::dvec3(v.normal), p - centre), 0.0);
    }
    expectWindingMatchesNormals(m);
    expectClosedConsistentSurface(m);
    expectQuadPolygonsShareAnEdge(m);
}

TEST(Torus, RefusesBadRadiiAndCounts) {
    EXPECT_NE(messageOf([] { makeTorus(8, 8, 0.3, 0.5); }).find("minor_radius"), std::string::npos);
    EXPECT_NE(messageOf([] { makeTorus(8, 8, 0.7, 0.0); }).find("minor_radius"), std::string::npos);
    EXPECT_NE(messageOf([] { makeTorus(8, 8, NAN, 0.1); }).find("radii"), std::string::npos);
    EXPECT_NE(messageOf([] { makeTorus(2, 8); }).find("rings"), std::string::npos);
    EXPECT_NE(messageOf([] { makeTorus(8, 2); }).find("sides"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Plane

TEST(Plane, LiesInYZeroFacingUpAndCounterClockwiseFromAbove) {
    const int n = 4;
    const MeshData m = makePlane(n);
    expectWellFormed(m);
    EXPECT_EQ(m.vertices.size(), (n + 1u) * (n + 1u));
    EXPECT_EQ(m.triangleCount(), 2u * n * n);
    glm::vec3 low(10.0f), high(-10.0f);
    for (const Vertex& v : m.vertices) {
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    EXPECT_EQ(low, glm::vec3(-1.0f, 0.0f, -1.0f));
    EXPECT_EQ(high, glm::vec3(1.0f, 0.0f, 1.0f));
    for (std::size_t t = 0; t < m.triangleCount(); ++t) EXPECT_GT(triangleCross(m, t).y, 0.0) << "triangle " << t;
    expectQuadPolygonsShareAnEdge(m);
}

// ---------------------------------------------------------------------------------------------
// buildMesh

TEST(BuildMesh, MapsDetailToEachShapesParameters) {
    const int d = 6;
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Sphere, d)).vertices.size(), makeUvSphere(d, 2 * d).vertices.size());
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Icosphere, 2)).triangleCount(), makeIcosphere(2).triangleCount());
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Cube, 3)).vertices.size(), makeCube(3).vertices.size());
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Plane, 5)).triangleCount(), makePlane(5).triangleCount());
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Torus, 10)).vertices.size(), 11u * 6u);  // rings d, sides d/2
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Torus, 3)).vertices.size(), 4u * 4u);    // sides never below 3
}

TEST(BuildMesh, RangesAreTheDocumentedOnes) {
    static_assert(detailRange(MeshShape::Sphere).min == 3 && detailRange(MeshShape::Sphere).max == 512);
    static_assert(detailRange(MeshShape::Icosphere).min == 0 && detailRange(MeshShape::Icosphere).max == 7);
    static_assert(detailRange(MeshShape::Torus).min == 3 && detailRange(MeshShape::Torus).max == 512);
    static_assert(detailRange(MeshShape::Cube).min == 1 && detailRange(MeshShape::Cube).max == 256);
    static_assert(detailRange(MeshShape::Plane).min == 1 && detailRange(MeshShape::Plane).max == 256);
    // Every in-range detail must also be accepted by the shape functions (the sphere doubles it).
    static_assert(2 * kSphereDetailRange.max <= kMaxShapeSegments && kTorusDetailRange.max <= kMaxShapeSegments);
    SUCCEED();
}

TEST(BuildMesh, RefusesDetailOutsideTheRangeNamingShapeAndValue) {
    for (MeshShape shape : {MeshShape::Sphere, MeshShape::Icosphere, MeshShape::Cube, MeshShape::Torus, MeshShape::Plane}) {
        const DetailRange range = detailRange(shape);
        EXPECT_NO_THROW(buildMesh(shapeDesc(shape, range.min))) << toString(shape);
        for (int bad : {range.min - 1, range.max + 1}) {
            const std::string message = messageOf([&] { buildMesh(shapeDesc(shape, bad)); });
            EXPECT_NE(message.find("mesh.detail"), std::string::npos) << message;
            EXPECT_NE(message.find(toString(shape)), std::string::npos) << message;
            EXPECT_NE(message.find("got " + std::to_string(bad)), std::string::npos) << message;
        }
    }
}

TEST(BuildMesh, LoadsObjFromTheResolvedPath) {
    MeshDesc desc{MeshShape::Obj, 0, "cube_no_normals.obj"};
    EXPECT_EQ(buildMesh(desc, kObjDir / "cube_no_normals.obj").triangleCount(), 12u);
    EXPECT_NE(messageOf([&] { buildMesh(desc); }).find("cube_no_normals.obj: file not found"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// computeVertexNormals, expandFlat, boundingSphere

MeshData hingeMesh() {
    // Triangle A in z = 0 with area 1, triangle B in x = 0 with area 1/2, sharing vertices 0 and 2.
    MeshData m;
    m.vertices = {{{0, 0, 0}, {}}, {{2, 0, 0}, {}}, {{0, 1, 0}, {}}, {{0, 0, 1}, {}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.triangle_polygon = {0, 1};
    return m;
}

TEST(VertexNormals, AreAreaWeighted) {
    MeshData m = hingeMesh();
    computeVertexNormals(m);
    // Sum of cross products: (0,0,2) + (1,0,0). Angle weighting would give (1,0,1)/sqrt(2) at vertex 0.
    const glm::dvec3 expected_shared = glm::normalize(glm::dvec3(1, 0, 2));
    for (std::uint32_t shared : {0u, 2u}) {
        EXPECT_NEAR(glm::length(nrm(m, shared) - expected_shared), 0.0, 1e-6) << "vertex " << shared;
    }
    EXPECT_NEAR(glm::length(nrm(m, 1) - glm::dvec3(0, 0, 1)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(nrm(m, 3) - glm::dvec3(1, 0, 0)), 0.0, 1e-6);
}

TEST(VertexNormals, DegenerateFacesGiveZeroNotNaN) {
    MeshData m;
    m.vertices = {{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {1, 0, 0}}, {{2, 0, 0}, {1, 0, 0}}, {{5, 5, 5}, {1, 0, 0}}};
    m.indices = {0, 1, 2};  // collinear: zero area; vertex 3 is in no triangle
    m.triangle_polygon = {0};
    computeVertexNormals(m);
    for (const Vertex& v : m.vertices) EXPECT_EQ(v.normal, glm::vec3(0.0f));
}

TEST(VertexNormals, RefuseOutOfRangeIndices) {
    MeshData m = hingeMesh();
    m.indices[5] = 9;
    EXPECT_NE(messageOf([&] { computeVertexNormals(m); }).find("9"), std::string::npos);
}

TEST(ExpandFlat, GivesOneUnitNormalPerPolygon) {
    const MeshData sphere = makeUvSphere(5, 8);
    const FlatMesh flat = expandFlat(sphere);
    ASSERT_EQ(flat.mesh.vertices.size(), sphere.indices.size());
    ASSERT_EQ(flat.face_centroid.size(), flat.mesh.vertices.size());
    ASSERT_EQ(flat.mesh.triangle_polygon, sphere.triangle_polygon);
    for (std::size_t i = 0; i < flat.mesh.indices.size(); ++i) ASSERT_EQ(flat.mesh.indices[i], i);
    std::map<std::uint32_t, glm::vec3> normal_of_polygon, centroid_of_polygon;
    for (std::size_t i = 0; i < flat.mesh.vertices.size(); ++i) {
        const std::uint32_t polygon = flat.mesh.triangle_polygon[i / 3];
        const glm::vec3 n = flat.mesh.vertices[i].normal;
        EXPECT_EQ(flat.mesh.vertices[i].position, sphere.vertices[sphere.indices[i]].position);
        const auto [it, inserted] = normal_of_polygon.try_emplace(polygon, n);
        EXPECT_EQ(it->second, n) << "polygon " << polygon << " has two normals";
        const auto [c, c_inserted] = centroid_of_polygon.try_emplace(polygon, flat.face_centroid[i]);
        EXPECT_EQ(c->second, flat.face_centroid[i]) << "polygon " << polygon << " has two centroids";
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(n, flat.face_centroid[i]), 0.0f);  // outward
    }
    EXPECT_EQ(normal_of_polygon.size(), trianglesPerPolygon(sphere).size());
    // Flat normals of the two triangles of a (non-planar-free) quad agree; the triangles are wound as
    // before, so the flat normal agrees with each triangle's geometric normal.
    expectWindingMatchesNormals(flat.mesh);
}

TEST(ExpandFlat, CentroidAndNormalAreAreaWeighted) {
    // One polygon of two triangles: A in z = 0 (area 1, centroid (2/3,1/3,0)), B in x = 0
    // (area 1/2, centroid (0,1/3,1/3)).
    MeshData m = hingeMesh();
    m.triangle_polygon = {7, 7};
    const FlatMesh flat = expandFlat(m);
    const glm::dvec3 expected_centroid = (1.0 * glm::dvec3(2.0 / 3, 1.0 / 3, 0) + 0.5 * glm::dvec3(0, 1.0 / 3, 1.0 / 3)) / 1.5;
    const glm::dvec3 expected_normal = glm::normalize(glm::dvec3(1, 0, 2));
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(glm::length(glm::dvec3(flat.face_centroid[i]) - expected_centroid), 0.0, 1e-6);
        EXPECT_NEAR(glm::length(glm::dvec3(flat.mesh.vertices[i].normal) - expected_normal), 0.0, 1e-6);
    }
}

TEST(ExpandFlat, ZeroAreaPolygonGetsZeroNormal) {
    MeshData m = hingeMesh();
    m.vertices.push_back({{3, 3, 3}, {}});
    m.vertices.push_back({{4, 4, 4}, {}});
    m.indices.insert(m.indices.end(), {4, 5, 4});  // degenerate triangle as its own polygon
    m.triangle_polygon.push_back(2);
    const FlatMesh flat = expandFlat(m);
    for (std::size_t i = 6; i < 9; ++i) {
        EXPECT_EQ(flat.mesh.vertices[i].normal, glm::vec3(0.0f));
        EXPECT_TRUE(std::isfinite(flat.face_centroid[i].x));
        EXPECT_NEAR(glm::length(glm::dvec3(flat.face_centroid[i]) - glm::dvec3(10.0 / 3)), 0.0, 1e-5);
    }
}

TEST(ExpandFlat, RefusesInconsistentMeshes) {
    MeshData m = hingeMesh();
    m.triangle_polygon.pop_back();
    EXPECT_NE(messageOf([&] { expandFlat(m); }).find("triangle_polygon"), std::string::npos);
    m = hingeMesh();
    m.indices[0] = 4;
    EXPECT_NE(messageOf([&] { expandFlat(m); }).find("4 vertices"), std::string::npos);
}

TEST(BoundingSphere, ContainsEveryVertexAroundTheBoxCentre) {
    MeshData m;
    m.vertices = {{{1, 2, 3}, {}}, {{3, 2, 3}, {}}, {{2, 6, 3}, {}}, {{2, 2, 1}, {}}};
    const BoundingSphere s = boundingSphere(m);
    EXPECT_EQ(s.center, glm::dvec3(2, 4, 2));  // centre of the box [1,3]x[2,6]x[1,3]
    double farthest = 0.0;
    for (const Vertex& v : m.vertices) farthest = std::max(farthest, glm::length(glm::dvec3(v.position) - s.center));
    EXPECT_DOUBLE_EQ(s.radius, farthest);
    const BoundingSphere unit = boundingSphere(makeUvSphere(8, 16));
    EXPECT_NEAR(glm::length(unit.center), 0.0, 1e-6);
    EXPECT_NEAR(unit.radius, 1.0, 1e-6);
    EXPECT_EQ(boundingSphere(MeshData{}).radius, 0.0);
}

// ---------------------------------------------------------------------------------------------
// OBJ loading

class TempDir : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("shadelab_mesh_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    fs::path dir_;
};

TEST(ObjLoader, CubeWithoutNormalsGetsComputedOutwardNormals) {
    const MeshData m = loadObj(kObjDir / "cube_no_normals.obj");
    expectWellFormed(m);
    EXPECT_EQ(m.vertices.size(), 8u);    // shared corners (no file normals to split them)
    EXPECT_EQ(m.triangleCount(), 12u);   // six quads triangulated
    const auto per_polygon = trianglesPerPolygon(m);
    EXPECT_EQ(per_polygon.size(), 6u);  // each original face one polygon
    for (const auto& [polygon, count] : per_polygon) EXPECT_EQ(count, 2);
    expectUnitNormals(m);
    for (const Vertex& v : m.vertices) EXPECT_GT(glm::dot(v.normal, v.position), 0.0f);
    expectWindingMatchesNormals(m);
    expectClosedConsistentSurface(m);
    // Flat shading gives each face its axis normal.
    const FlatMesh flat = expandFlat(m);
    for (std::size_t i = 0; i < flat.mesh.vertices.size(); ++i) {
        const glm::vec3 n = flat.mesh.vertices[i].normal;
        EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(n, flat.face_centroid[i]), 1.0f, 1e-6f);  // centroid at the face centre
    }
}

TEST(ObjLoader, UsesFileNormalsWhenEveryFaceHasThem) {
    const MeshData m = loadObj(kObjDir / "quad_with_normals.obj");
    EXPECT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.triangleCount(), 2u);
    EXPECT_EQ(trianglesPerPolygon(m).size(), 1u);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(glm::dvec3(v.normal) - glm::dvec3(0, 0.6, 0.8)), 0.0, 1e-6);
    }
}

TEST(ObjLoader, ComputedNormalsAreAreaWeighted) {
    const MeshData m = loadObj(kObjDir / "hinge.obj");
    ASSERT_EQ(m.vertices.size(), 4u);
    const glm::dvec3 expected_shared = glm::normalize(glm::dvec3(1, 0, 2));
    int shared_seen = 0;
    for (const Vertex& v : m.vertices) {
        if (v.position.x == 0.0f && v.position.z == 0.0f) {  // (0,0,0) and (0,1,0)
            EXPECT_NEAR(glm::length(glm::dvec3(v.normal) - expected_shared), 0.0, 1e-6);
            ++shared_seen;
        }
    }
    EXPECT_EQ(shared_seen, 2);
}

TEST(ObjLoader, TriangulatesConcaveFacesInsideThePolygon) {
    const MeshData m = loadObj(kObjDir / "l_shape.obj");
    EXPECT_EQ(m.triangleCount(), 4u);
    EXPECT_EQ(trianglesPerPolygon(m).size(), 1u);
    double area = 0.0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::dvec3 c = triangleCross(m, t);
        EXPECT_GT(c.z, 0.0) << "triangle " << t << " flipped or degenerate";
        area += 0.5 * glm::length(c);
    }
    EXPECT_NEAR(area, 3.0, 1e-9);  // exactly the L's area: no triangle outside it
}

TEST(ObjLoader, AcceptsRelativeIndices) {
    const MeshData m = loadObj(kObjDir / "relative_indices.obj");
    ASSERT_EQ(m.triangleCount(), 1u);
    EXPECT_GT(triangleCross(m, 0).z, 0.0);
}

struct MalformedObj {
    const char* file;
    const char* expected;  // part of the message after "<path>"
};

class ObjLoaderRefuses : public ::testing::TestWithParam<MalformedObj> {};

TEST_P(ObjLoaderRefuses, WithAMessageNamingFileAndProblem) {
    const fs::path path = kObjDir / GetParam().file;
    const std::string message = messageOf([&] { loadObj(path); });
    EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;  // starts with the path
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    MalformedFiles, ObjLoaderRefuses,
    ::testing::Values(
        MalformedObj{"bad_index.obj", ":5: face vertex index 5 is out of range: the file defines 3 vertices"},
        MalformedObj{"missing_vertex.obj", ":4: vertex needs 3 to 6 numbers, got 2"},
        MalformedObj{"nan_coordinate.obj", ":3: vertex component 'nan' is not finite"},
        MalformedObj{"empty.obj", ": file is empty"},
        MalformedObj{"garbage.obj", ": no faces ('f' lines) found; line 1 is not an OBJ statement: 'This is not"},
        MalformedObj{"comments_only.obj", ": no faces ('f' lines) found"},
        MalformedObj{"bad_number.obj", ":3: vertex component '1x' is not a number"},
        MalformedObj{"zero_index.obj", ":4: face vertex index 0 is invalid"},
        MalformedObj{"two_corner_face.obj", ":3: face has 2 vertices, needs at least 3"},
        MalformedObj{"bad_normal_index.obj", ":5: face normal index 2 is out of range"},
        MalformedObj{"does_not_exist.obj", ": file not found"}),
    [](const ::testing::TestParamInfo<MalformedObj>& info) {
        std::string name = fs::path(info.param.file).stem().string();
        for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
        return name;
    });

using ObjLoaderFiles = TempDir;

TEST_F(ObjLoaderFiles, RefusesFilesOverTheSizeLimitBeforeParsing) {
    const fs::path small = write("small.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto size = fs::file_size(small);
    EXPECT_EQ(loadObj(small, size).triangleCount(), 1u);  // exactly at the limit is fine
    const std::string message = messageOf([&] { loadObj(small, size - 1); });
    EXPECT_NE(message.find("small.obj: file is " + std::to_string(size) + " bytes, over the limit of " +
                           std::to_string(size - 1)),
              std::string::npos)
        << message;
    // A sparse file one byte over the real limit: refused from its size alone (nothing is read).
    const fs::path huge = dir_ / "huge.obj";
    std::ofstream(huge).close();
    fs::resize_file(huge, kMaxObjFileBytes + 1);
    const std::string huge_message = messageOf([&] { loadObj(huge); });
    EXPECT_NE(huge_message.find("over the limit of " + std::to_string(kMaxObjFileBytes)), std::string::npos)
        << huge_message;
}

TEST_F(ObjLoaderFiles, RefusesBinaryDataAndFolders) {
    const fs::path binary = write("binary.obj", std::string("v 0 0 0\n\0\x01\x02", 11));
    EXPECT_NE(messageOf([&] { loadObj(binary); }).find("binary data"), std::string::npos);
    EXPECT_NE(messageOf([&] { loadObj(dir_); }).find("not a regular file"), std::string::npos);
}

TEST_F(ObjLoaderFiles, RefusesInfiniteAndOverflowingCoordinates) {
    for (const char* value : {"inf", "-infinity", "1e999"}) {
        const fs::path path = write("inf.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 ") + value + " 0\nf 1 2 3\n");
        const std::string message = messageOf([&] { loadObj(path); });
        EXPECT_NE(message.find(":3: vertex component '" + std::string(value) + "' is not finite"), std::string::npos)
            << message;
    }
    const fs::path normal = write("nan_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 nan\nf 1//1 2//1 3//1\n");
    EXPECT_NE(messageOf([&] { loadObj(normal); }).find(":4: normal component 'nan' is not finite"), std::string::npos);
}

TEST_F(ObjLoaderFiles, RefusesRelativeIndexBeforeAnyVertex) {
    const fs::path path = write("relative.obj", "v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n");
    EXPECT_NE(messageOf([&] { loadObj(path); }).find(":2: face vertex index -2 is out of range: only 1"),
              std::string::npos);
}

TEST_F(ObjLoaderFiles, IgnoresFileNormalsWhenSomeFacesLackThem) {
    // Face 1 has a (deliberately wrong) file normal, face 2 has none: normals are computed for all.
    const fs::path path = write("partial.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 1 0 0\n"
                                               "f 1//1 2//1 3//1\nf 1 3 4\n");
    const MeshData m = loadObj(path);
    EXPECT_EQ(m.vertices.size(), 4u);
    for (const Vertex& v : m.vertices) EXPECT_NEAR(glm::length(glm::dvec3(v.normal) - glm::dvec3(0, 0, 1)), 0.0, 1e-6);
}

TEST_F(ObjLoaderFiles, SplitsVerticesOnlyWhereTheNormalDiffers) {
    // Two triangles share vertices 1 and 3; the shared corners carry normal 1 in both faces except
    // vertex 3 in the second face, which uses normal 2: 5 distinct (position, normal) pairs.
    const fs::path path = write("split.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 1 0\n"
                                             "f 1//1 2//1 3//1\nf 1//1 3//2 4//1\n");
    const MeshData m = loadObj(path);
    EXPECT_EQ(m.vertices.size(), 5u);
    EXPECT_EQ(m.indices[0], m.indices[3]);  // vertex 1 shared
    EXPECT_NE(m.indices[2], m.indices[4]);  // vertex 3 split by its normal
}

TEST_F(ObjLoaderFiles, ReadsCrlfFilesAndNumbersPolygonsAcrossObjects) {
    const fs::path path = write("two_objects.obj", "o first\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\n"
                                                   "f 1 2 3 4\r\no second\r\nv 0 0 1\r\nf 1 2 5\r\n");
    const MeshData m = loadObj(path);
    EXPECT_EQ(m.triangleCount(), 3u);
    EXPECT_EQ(m.vertices.size(), 5u);  // vertex indices are global in OBJ, so 1 and 2 are shared
    EXPECT_EQ(m.triangle_polygon, (std::vector<std::uint32_t>{0, 0, 1}));
}

TEST_F(ObjLoaderFiles, LoadsAMillionTriangles) {
    // A 500 x 1000 grid of quads written as 1,000,000 triangle faces.
    const int columns = 500, rows = 1000;
    const fs::path path = dir_ / "million.obj";
    {
        std::FILE* file = std::fopen(path.c_str(), "wb");
        ASSERT_NE(file, nullptr);
        for (int j = 0; j <= rows; ++j) {
            for (int i = 0; i <= columns; ++i) std::fprintf(file, "v %d 0 %d\n", i, -j);
        }
        const int row = columns + 1;
        for (int j = 0; j < rows; ++j) {
            for (int i = 0; i < columns; ++i) {
                const int a = j * row + i + 1;
                std::fprintf(file, "f %d %d %d\nf %d %d %d\n", a, a + 1, a + 1 + row, a, a + 1 + row, a + row);
            }
        }
        std::fclose(file);
    }
    const MeshData m = loadObj(path);
    EXPECT_EQ(m.triangleCount(), 1000000u);
    EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>((columns + 1) * (rows + 1)));
    EXPECT_EQ(m.triangle_polygon.back(), 999999u);
    // The grid lies in y = 0 and is counter-clockwise seen from +y.
    EXPECT_NEAR(glm::length(nrm(m, 0) - glm::dvec3(0, 1, 0)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(nrm(m, static_cast<std::uint32_t>(m.vertices.size() / 2)) - glm::dvec3(0, 1, 0)), 0.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Texture coordinates

namespace uvcheck {

// Every uv in [0, max_u] x [0, 1]; no triangle interpolates across the wrap (u span <= max_span);
// every triangle is counter-clockwise in uv as it is in space, so the image is not mirrored seen
// from outside.
void expectSeamFreeUnmirroredUvs(const MeshData& m, const std::string& name, float max_u = 1.0f,
                                 double max_span = 0.5) {
    ASSERT_TRUE(m.has_uvs) << name;
    EXPECT_EQ(m.polygons_without_uvs, 0u) << name;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec2 uv = m.vertices[i].uv;
        ASSERT_TRUE(uv.x >= 0.0f && uv.x <= max_u && uv.y >= 0.0f && uv.y <= 1.0f)
            << name << " vertex " << i << " uv " << uv.x << ", " << uv.y;
    }
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::dvec2 a(m.vertices[m.indices[3 * t]].uv), b(m.vertices[m.indices[3 * t + 1]].uv),
            c(m.vertices[m.indices[3 * t + 2]].uv);
        const double span = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
        ASSERT_LE(span, max_span) << name << " triangle " << t << " wraps around the seam";
        const double uv_area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        ASSERT_GT(uv_area, 0.0) << name << " triangle " << t << " is mirrored or degenerate in uv";
    }
}

double uOf(const glm::dvec3& p) {
    double phi = std::atan2(p.x, p.z);
    if (phi < 0.0) phi += 2.0 * M_PI;
    return phi / (2.0 * M_PI);
}

}  // namespace uvcheck

TEST(MeshUv, EveryShapeHasSeamFreeUnmirroredUvsInTheUnitSquare) {
    uvcheck::expectSeamFreeUnmirroredUvs(makeUvSphere(5, 7), "sphere 5x7");
    uvcheck::expectSeamFreeUnmirroredUvs(makeUvSphere(32, 64), "sphere 32x64");
    // The icosphere's triangles across the seam reach past u = 1 (by less than one triangle).
    for (int s = 0; s <= 4; ++s) {
        uvcheck::expectSeamFreeUnmirroredUvs(makeIcosphere(s), "icosphere " + std::to_string(s), 1.5f);
    }
    // Each cube face is one 0..1 square: a single quad spans the whole of u, and there is no seam.
    uvcheck::expectSeamFreeUnmirroredUvs(makeCube(1), "cube 1", 1.0f, 1.0);
    uvcheck::expectSeamFreeUnmirroredUvs(makeCube(3), "cube 3");
    uvcheck::expectSeamFreeUnmirroredUvs(makeTorus(12, 6), "torus");
    uvcheck::expectSeamFreeUnmirroredUvs(makePlane(4), "plane");
}

TEST(MeshUv, UvSphereMapsLongitudeAndLatitudeWithASeamColumn) {
    const int stacks = 6, slices = 8;
    const MeshData m = makeUvSphere(stacks, slices);
    int seam_copies = 0;
    for (const Vertex& v : m.vertices) {
        const glm::dvec3 p(v.position);
        if (std::abs(p.y) == 1.0) {  // a pole: v is 1 (north) or 0 (south), u the middle of a slice
            EXPECT_EQ(v.uv.y, p.y > 0.0 ? 1.0f : 0.0f);
            EXPECT_NEAR(std::fmod(v.uv.x * slices, 1.0), 0.5, 1e-6);
            continue;
        }
        EXPECT_NEAR(v.uv.y, 1.0 - std::acos(p.y) / M_PI, 1e-6);
        if (v.uv.x == 1.0f) {
            ++seam_copies;
            EXPECT_NEAR(uvcheck::uOf(p), 0.0, 1e-6) << "the u = 1 column lies on the u = 0 meridian (+z)";
        } else {
            EXPECT_NEAR(v.uv.x, uvcheck::uOf(p), 1e-6);
        }
    }
    EXPECT_EQ(seam_copies, stacks - 1);
    // The copies repeat the u = 0 vertex's position and normal bit for bit.
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        if (m.vertices[i].uv.x != 1.0f) continue;
        bool twin = false;
        for (const Vertex& w : m.vertices) {
            twin |= w.uv.x == 0.0f && w.position == m.vertices[i].position && w.normal == m.vertices[i].normal;
        }
        EXPECT_TRUE(twin) << "seam vertex " << i;
    }
}

TEST(MeshUv, IcosphereUvFollowsThePositionExceptOnSeamAndPoles) {
    const MeshData m = makeIcosphere(3);
    int shifted = 0;
    for (const Vertex& v : m.vertices) {
        const glm::dvec3 p(v.position);
        EXPECT_NEAR(v.uv.y, 1.0 - std::acos(std::clamp(p.y, -1.0, 1.0)) / M_PI, 1e-6);
        if (p.x == 0.0 && p.z == 0.0) continue;
        const double expected = uvcheck::uOf(p);
        if (std::abs(v.uv.x - expected) > 1e-6) {
            EXPECT_NEAR(v.uv.x, expected + 1.0, 1e-6) << "only seam copies differ, by exactly 1";
            ++shifted;
        }
    }
    EXPECT_GT(shifted, 0) << "triangles cross the seam at level 3";
    // Each pole (a midpoint from level 1 on) has six triangles, each with its own copy of the pole.
    std::set<std::uint32_t> pole_corners;
    for (const std::uint32_t i : m.indices) {
        const glm::vec3& p = m.vertices[i].position;
        if (p.x == 0.0f && p.z == 0.0f) pole_corners.insert(i);
    }
    EXPECT_EQ(pole_corners.size(), 12u);
}

TEST(MeshUv, CubeFacesAndPlaneSpanTheUnitSquare) {
    const MeshData cube = makeCube(2);
    std::map<std::tuple<float, float, float>, std::pair<glm::vec2, glm::vec2>> per_face;
    for (const Vertex& v : cube.vertices) {
        auto [it, inserted] = per_face.try_emplace({v.normal.x, v.normal.y, v.normal.z}, std::pair{v.uv, v.uv});
        it->second.first = glm::min(it->second.first, v.uv);
        it->second.second = glm::max(it->second.second, v.uv);
    }
    ASSERT_EQ(per_face.size(), 6u);
    for (const auto& [normal, range] : per_face) {
        EXPECT_EQ(range.first, glm::vec2(0.0f));
        EXPECT_EQ(range.second, glm::vec2(1.0f));
    }
    for (const Vertex& v : makePlane(4).vertices) {
        EXPECT_FLOAT_EQ(v.uv.x, 0.5f * (v.position.x + 1.0f));
        EXPECT_FLOAT_EQ(v.uv.y, 0.5f * (1.0f - v.position.z));
    }
}

TEST(MeshUv, TorusSeamsRepeatPositionsWithUAndVAtBothEnds) {
    const int rings = 8, sides = 5;
    const MeshData m = makeTorus(rings, sides);
    const auto at = [&](int i, int j) { return m.vertices[static_cast<std::size_t>(i * (sides + 1) + j)]; };
    for (int j = 0; j <= sides; ++j) {
        EXPECT_EQ(at(rings, j).position, at(0, j).position);
        EXPECT_EQ(at(rings, j).normal, at(0, j).normal);
        EXPECT_EQ(at(0, j).uv.x, 1.0f);
        EXPECT_EQ(at(rings, j).uv.x, 0.0f);
    }
    for (int i = 0; i <= rings; ++i) {
        EXPECT_EQ(at(i, sides).position, at(i, 0).position);
        EXPECT_EQ(at(i, 0).uv.y, 0.0f);
        EXPECT_EQ(at(i, sides).uv.y, 1.0f);
    }
}

TEST(MeshUv, FlatExpansionKeepsEachCornersUv) {
    const MeshData sphere = makeUvSphere(4, 6);
    const FlatMesh flat = expandFlat(sphere);
    EXPECT_TRUE(flat.mesh.has_uvs);
    for (std::size_t i = 0; i < sphere.indices.size(); ++i) {
        EXPECT_EQ(flat.mesh.vertices[i].uv, sphere.vertices[sphere.indices[i]].uv);
    }
}

TEST(MeshUv, SeamCopiesAreOneVertexForTheWireframe) {
    for (const MeshData& m : {makeUvSphere(4, 6), makeIcosphere(2), makeTorus(6, 4)}) {
        for (const MeshEdge& e : polygonEdges(m)) {
            EXPECT_GE(e.triangle1, 0) << "closed surface: edge " << e.a << "-" << e.b << " has two sides";
        }
    }
}

TEST_F(TempDir, ObjTextureCoordinatesComeFromVtLines) {
    const fs::path path = write("quad.obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                "vt 0 0\nvt 0.25 0\nvt 0.25 0.5 0\nvt -1 2.5\n"
                                "f 1/1 2/2 3/3 4/4\n");
    const MeshData m = loadObj(path);
    ASSERT_TRUE(m.has_uvs);
    EXPECT_EQ(m.polygons_without_uvs, 0u);
    ASSERT_EQ(m.vertices.size(), 4u);
    std::map<std::pair<float, float>, glm::vec2> uv_at;
    for (const Vertex& v : m.vertices) uv_at[{v.position.x, v.position.y}] = v.uv;
    EXPECT_EQ(uv_at[std::pair(0.0f, 0.0f)], glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(uv_at[std::pair(1.0f, 0.0f)], glm::vec2(0.25f, 0.0f));
    EXPECT_EQ(uv_at[std::pair(1.0f, 1.0f)], glm::vec2(0.25f, 0.5f));  // w ignored
    EXPECT_EQ(uv_at[std::pair(0.0f, 1.0f)], glm::vec2(-1.0f, 2.5f));  // outside 0..1: the wrap decides
}

TEST_F(TempDir, ObjVtWithOneNumberHasVZero) {
    const MeshData m = loadObj(write("one.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5\nvt 0.25\nvt 1\nf 1/1 2/2 3/3\n"));
    ASSERT_TRUE(m.has_uvs);
    for (const Vertex& v : m.vertices) EXPECT_EQ(v.uv.y, 0.0f);
    EXPECT_EQ(m.vertices[0].uv.x, 0.5f);
}

TEST_F(TempDir, ObjSplitsAPositionByUvButKeepsItsComputedNormal) {
    // Two triangles share the edge 2-3 in space, with different vt on each side (a texture seam).
    const fs::path path = write("seam.obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\n"
                                "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvt 0.7 0.7\nvt 0.9 0.9\n"
                                "f 1/1 2/2 3/3\nf 2/4 4/5 3/6\n");
    const MeshData m = loadObj(path);
    ASSERT_TRUE(m.has_uvs);
    EXPECT_EQ(m.vertices.size(), 6u) << "positions 2 and 3 have two uvs each";
    const MeshData without = loadObj(write("plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 2 4 3\n"));
    EXPECT_FALSE(without.has_uvs);
    ASSERT_EQ(without.vertices.size(), 4u);
    for (const Vertex& v : m.vertices) {
        for (const Vertex& w : without.vertices) {
            if (w.position == v.position) {
                EXPECT_EQ(v.normal, w.normal) << "same normal as without the split";
            }
        }
    }
}

TEST_F(TempDir, ObjWhereOnlySomeFacesHaveVtHasNoUvs) {
    const fs::path path = write("partial.obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                "f 1/1 2/2 3/3\nf 2 4 3\nf 3 2 4\n");
    const MeshData m = loadObj(path);
    EXPECT_FALSE(m.has_uvs);
    EXPECT_EQ(m.polygons_without_uvs, 2u);
    for (const Vertex& v : m.vertices) EXPECT_EQ(v.uv, glm::vec2(0.0f));
    EXPECT_EQ(m.vertices.size(), 4u) << "without uvs the vt indices do not split vertices";
    EXPECT_EQ(missingUvReason(m),
              "the mesh has no texture coordinates: 2 of 3 faces have no vt (uvs are used only when every face has them)");
    const MeshData none = loadObj(write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_EQ(none.polygons_without_uvs, 1u);
    EXPECT_EQ(missingUvReason(none), "the mesh has no texture coordinates (no face has vt)");
    EXPECT_EQ(missingUvReason(makeCube(1)), "");
}

TEST_F(TempDir, BadVtIndicesAndValuesNameTheLine) {
    const std::string header = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n";
    struct Case {
        const char* face;
        const char* expected;
    };
    const Case cases[] = {
        {"f 1/1 2/2 3/3\n", ":6: face texture coordinate index 3 is out of range: the file defines 2"},
        {"f 1/-3 2/1 3/2\n", ":6: face texture coordinate index -3 is out of range"},
        {"f 1/0 2/1 3/2\n", ":6: face texture coordinate index 0 is invalid"},
        {"f 1/x 2/1 3/2\n", ":6: face texture coordinate index 'x' is not an integer"},
        {"vt 0 abc\nf 1/1 2/2 3/3\n", ":6: texture coordinate component 'abc' is not a number"},
        {"vt 0 1e999\nf 1/1 2/2 3/3\n", ":6: texture coordinate component '1e999' is not finite"},
        {"vt\nf 1/1 2/2 3/3\n", ":6: texture coordinate needs 1 to 3 numbers, got 0"},
    };
    for (const Case& c : cases) {
        const fs::path path = write("bad.obj", header + c.face);
        const std::string message = messageOf([&] { loadObj(path); });
        EXPECT_NE(message.find(path.string() + c.expected), std::string::npos) << c.face << " gave: " << message;
    }
}

}  // namespace
}  // namespace shadelab
