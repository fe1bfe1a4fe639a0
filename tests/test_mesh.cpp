// test_mesh.cpp — built-in shapes, area-weighted normals, the flat expansion and the OBJ loader.
#include "shadelab/mesh.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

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

// A closed, consistently wound surface: every directed edge appears once and its reverse once.
void expectClosedConsistentSurface(const MeshData& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            ++directed[{m.indices[3 * t + k], m.indices[3 * t + (k + 1) % 3]}];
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
    EXPECT_EQ(m.vertices.size(), 2u + (stacks - 1u) * slices);             // one vertex per pole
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
        // Closed genus-0 surface: V - E + F = 2 with E = 3F/2.
        EXPECT_EQ(m.vertices.size(), 2u + faces / 2u) << "subdivisions " << s;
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
    EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(rings * sides));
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
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Torus, 10)).vertices.size(), 10u * 5u);  // rings d, sides d/2
    EXPECT_EQ(buildMesh(shapeDesc(MeshShape::Torus, 3)).vertices.size(), 3u * 3u);    // sides never below 3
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

}  // namespace
}  // namespace shadelab
