// obj_loader.cpp — Wavefront OBJ files through tinyobjloader, made strict.
//
// tinyobjloader is lenient: a coordinate it cannot read ("nan", "abc") silently becomes 0, and an
// out-of-range face index is only a warning. shadelab refuses such files instead, so a scan over the
// text runs first and reports the first problem with its line number; tinyobjloader then parses the
// same (already read) text. Faces are kept whole (triangulate = false) and triangulated here, so each
// original face keeps one polygon id for flat shading.
#include "shadelab/mesh.h"

#include "file_reader.h"
#include "shadelab/std_compat.h"

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace shadelab {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem) {
    throw MeshError(path.string() + ": " + problem);
}

[[noreturn]] void failAt(const std::filesystem::path& path, std::size_t line, const std::string& problem) {
    throw MeshError(path.string() + ":" + std::to_string(line) + ": " + problem);
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Splits a line into whitespace-separated tokens (views into the line).
void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isBlank(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isBlank(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
}

enum class NumberStatus { Ok, NotANumber, NotFinite };

NumberStatus parseNumber(std::string_view token, double& value) {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+', OBJ allows it
    const auto [end, ec] = std_compat::fromChars(first, last, value);
    if (ec == std::errc::result_out_of_range) return NumberStatus::NotFinite;
    if (ec != std::errc() || end != last) return NumberStatus::NotANumber;
    // tinyobjloader and the GPU hold coordinates as float: past float's range (1e39) they become inf.
    return std::abs(value) <= std::numeric_limits<float>::max() ? NumberStatus::Ok : NumberStatus::NotFinite;
}

std::string quoted(std::string_view text) {
    constexpr std::size_t kMaxShown = 60;
    std::string shown(text.substr(0, kMaxShown));
    for (char& c : shown) {
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    return "'" + shown + (text.size() > kMaxShown ? "...'" : "'");
}

// A positive index that points past the elements defined so far; OBJ allows forward references
// in principle, so it is judged against the final count at the end of the scan.
struct ForwardReference {
    std::size_t line;
    long long index;
    const char* kind;  // "vertex", "normal", "texture coordinate"
};

struct ObjCounts {
    long long vertices = 0;
    long long normals = 0;
    long long texcoords = 0;
    long long faces = 0;
};

std::string plural(const char* kind) {
    const std::string singular(kind);
    return singular == "vertex" ? "vertices" : singular + "s";
}

// Checks one index of a face corner; `defined` is how many elements exist so far.
void checkIndex(const std::filesystem::path& path, std::size_t line, std::string_view text,
                const char* kind, long long defined, std::vector<ForwardReference>& forward) {
    long long index = 0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') ++first;
    const auto [end, ec] = std::from_chars(first, last, index);
    if (ec != std::errc() || end != last) {
        failAt(path, line, std::string("face ") + kind + " index " + quoted(text) + " is not an integer");
    }
    if (index == 0) failAt(path, line, std::string("face ") + kind + " index 0 is invalid (OBJ counts from 1)");
    if (index < 0 && -index > defined) {
        failAt(path, line, std::string("face ") + kind + " index " + std::to_string(index) +
                               " is out of range: only " + std::to_string(defined) + " " + plural(kind) +
                               " are defined before it");
    }
    if (index > defined) forward.push_back({line, index, kind});
}

void checkFaceCorner(const std::filesystem::path& path, std::size_t line, std::string_view corner,
                     const ObjCounts& counts, std::vector<ForwardReference>& forward) {
    // v, v/vt, v//vn or v/vt/vn
    const std::size_t slash1 = corner.find('/');
    checkIndex(path, line, corner.substr(0, slash1), "vertex", counts.vertices, forward);
    if (slash1 == std::string_view::npos) return;
    const std::string_view rest = corner.substr(slash1 + 1);
    const std::size_t slash2 = rest.find('/');
    const std::string_view texcoord = rest.substr(0, slash2);
    if (!texcoord.empty()) checkIndex(path, line, texcoord, "texture coordinate", counts.texcoords, forward);
    if (slash2 == std::string_view::npos) {
        if (texcoord.empty()) failAt(path, line, "face corner " + quoted(corner) + " is malformed");
        return;
    }
    const std::string_view normal = rest.substr(slash2 + 1);
    if (normal.empty() || normal.find('/') != std::string_view::npos) {
        failAt(path, line, "face corner " + quoted(corner) + " is malformed");
    }
    checkIndex(path, line, normal, "normal", counts.normals, forward);
}

void checkNumbers(const std::filesystem::path& path, std::size_t line, std::string_view line_text,
                  const std::vector<std::string_view>& tokens, std::size_t min_count,
                  std::size_t max_count, const char* what) {
    const std::size_t count = tokens.size() - 1;
    if (count < min_count || count > max_count) {
        const std::string expected = min_count == max_count
                                         ? std::to_string(min_count)
                                         : std::to_string(min_count) + " to " + std::to_string(max_count);
        failAt(path, line, std::string(what) + " needs " + expected + " numbers, got " +
                               std::to_string(count) + " in " + quoted(line_text));
    }
    for (std::size_t i = 1; i < tokens.size(); ++i) {
        double value = 0.0;
        switch (parseNumber(tokens[i], value)) {
            case NumberStatus::Ok: break;
            case NumberStatus::NotANumber:
                failAt(path, line, std::string(what) + " component " + quoted(tokens[i]) + " is not a number");
            case NumberStatus::NotFinite:
                failAt(path, line, std::string(what) + " component " + quoted(tokens[i]) +
                                       " is not finite (NaN, infinite or out of range)");
        }
    }
}

// The strict scan: every statement shadelab uses is checked, with its line number.
ObjCounts scanObjText(const std::filesystem::path& path, const std::string& text) {
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        fail(path, "binary data (a NUL byte at offset " + std::to_string(nul) + "), not an OBJ text file");
    }
    ObjCounts counts;
    std::vector<ForwardReference> forward;
    std::vector<std::string_view> tokens;
    std::size_t first_unknown_line = 0;
    std::string first_unknown_text;
    std::size_t line = 0;
    std::size_t pos = 0;
    const std::string_view all(text);
    while (pos < all.size()) {
        std::size_t end = all.find('\n', pos);
        if (end == std::string_view::npos) end = all.size();
        std::string_view line_text = all.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        // A trailing backslash continues the statement on the next line; tinyobjloader does not
        // support that, so such files are refused rather than misread.
        tokenize(line_text, tokens);
        if (tokens.empty() || tokens[0].front() == '#') continue;
        if (tokens.back() == "\\") failAt(path, line, "line continuations ('\\') are not supported");
        const std::string_view keyword = tokens[0];
        if (keyword == "v") {
            // x y z [w], or x y z r g b (vertex colours)
            checkNumbers(path, line, line_text, tokens, 3, 6, "vertex");
            ++counts.vertices;
        } else if (keyword == "vn") {
            checkNumbers(path, line, line_text, tokens, 3, 3, "normal");
            ++counts.normals;
        } else if (keyword == "vt") {
            checkNumbers(path, line, line_text, tokens, 1, 3, "texture coordinate");
            ++counts.texcoords;
        } else if (keyword == "f") {
            if (tokens.size() < 4) {
                failAt(path, line, "face has " + std::to_string(tokens.size() - 1) +
                                       " vertices, needs at least 3");
            }
            // tinyobjloader keeps a face's corner count in an unsigned char.
            if (tokens.size() - 1 > 255) {
                failAt(path, line, "face has " + std::to_string(tokens.size() - 1) +
                                       " vertices; at most 255 are supported");
            }
            for (std::size_t i = 1; i < tokens.size(); ++i) checkFaceCorner(path, line, tokens[i], counts, forward);
            ++counts.faces;
        } else if (first_unknown_line == 0 &&
                   !(keyword == "o" || keyword == "g" || keyword == "s" || keyword == "usemtl" ||
                     keyword == "mtllib" || keyword == "l" || keyword == "p" || keyword == "vp" ||
                     keyword == "mg" || keyword == "vw" || keyword == "t")) {
            first_unknown_line = line;
            first_unknown_text = quoted(line_text);
        }
    }
    for (const ForwardReference& ref : forward) {
        const long long defined = ref.kind[0] == 'v' ? counts.vertices
                                  : ref.kind[0] == 'n' ? counts.normals
                                                       : counts.texcoords;
        if (ref.index > defined) {
            failAt(path, ref.line, std::string("face ") + ref.kind + " index " + std::to_string(ref.index) +
                                       " is out of range: the file defines " + std::to_string(defined) +
                                       " " + plural(ref.kind));
        }
    }
    if (counts.faces == 0) {
        std::string problem = "no faces ('f' lines) found";
        if (first_unknown_line != 0) {
            problem += "; line " + std::to_string(first_unknown_line) + " is not an OBJ statement: " +
                       first_unknown_text;
        }
        fail(path, problem);
    }
    if (counts.vertices > std::numeric_limits<int>::max() || counts.normals > std::numeric_limits<int>::max()) {
        fail(path, "too many vertices or normals for tinyobjloader's int indices");
    }
    return counts;
}

// Ear clipping in the plane of the polygon (Newell normal), so concave faces triangulate correctly.
// Falls back to a fan where no ear can be found (a self-intersecting or degenerate polygon).
void triangulatePolygon(const std::vector<glm::dvec3>& points, std::vector<std::size_t>& out_corners) {
    const std::size_t n = points.size();
    if (n == 3) {
        out_corners.insert(out_corners.end(), {0, 1, 2});
        return;
    }
    glm::dvec3 newell(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3& a = points[i];
        const glm::dvec3& b = points[(i + 1) % n];
        newell += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const glm::dvec3 magnitude = glm::abs(newell);
    const auto fan = [&](const std::vector<std::size_t>& ring) {
        for (std::size_t i = 1; i + 1 < ring.size(); ++i) out_corners.insert(out_corners.end(), {ring[0], ring[i], ring[i + 1]});
    };
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = i;
    if (!(magnitude.x + magnitude.y + magnitude.z > 0.0)) {
        fan(ring);
        return;
    }
    // Drop the dominant axis; swap the kept axes where needed so the polygon is counter-clockwise in 2D.
    const int drop = magnitude.x >= magnitude.y && magnitude.x >= magnitude.z ? 0 : (magnitude.y >= magnitude.z ? 1 : 2);
    const int u_axis = (drop + 1) % 3;
    const int v_axis = (drop + 2) % 3;
    const bool flip = newell[drop] < 0.0;
    std::vector<glm::dvec2> flat(n);
    for (std::size_t i = 0; i < n; ++i) {
        flat[i] = flip ? glm::dvec2(points[i][v_axis], points[i][u_axis]) : glm::dvec2(points[i][u_axis], points[i][v_axis]);
    }
    const auto cross2 = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
        return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    while (ring.size() > 3) {
        bool clipped = false;
        for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
            const std::size_t ia = ring[(k + ring.size() - 1) % ring.size()];
            const std::size_t ib = ring[k];
            const std::size_t ic = ring[(k + 1) % ring.size()];
            if (!(cross2(flat[ia], flat[ib], flat[ic]) > 0.0)) continue;  // reflex or flat corner
            bool contains_other = false;
            for (const std::size_t other : ring) {
                if (other == ia || other == ib || other == ic) continue;
                const glm::dvec2 p = flat[other];
                if (cross2(flat[ia], flat[ib], p) >= 0.0 && cross2(flat[ib], flat[ic], p) >= 0.0 &&
                    cross2(flat[ic], flat[ia], p) >= 0.0) {
                    contains_other = true;
                    break;
                }
            }
            if (contains_other) continue;
            out_corners.insert(out_corners.end(), {ia, ib, ic});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped) {
            fan(ring);
            return;
        }
    }
    fan(ring);
}

// computeVertexNormals (mesh.h) with the sums taken per file position instead of per vertex:
// the same area-weighted normal, shared by every copy of a position (copies differ only in uv).
void computeNormalsPerPosition(MeshData& mesh, const std::vector<std::uint32_t>& position_of_vertex,
                               std::size_t position_count) {
    std::vector<glm::dvec3> sums(position_count, glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::dvec3 pa(mesh.vertices[a].position), pb(mesh.vertices[b].position), pc(mesh.vertices[c].position);
        const glm::dvec3 w = glm::cross(pb - pa, pc - pa);
        sums[position_of_vertex[a]] += w;
        sums[position_of_vertex[b]] += w;
        sums[position_of_vertex[c]] += w;
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::dvec3& sum = sums[position_of_vertex[i]];
        const double length = glm::length(sum);
        mesh.vertices[i].normal = length > 1e-300 && std::isfinite(length) ? glm::vec3(sum / length) : glm::vec3(0.0f);
    }
}

}  // namespace

MeshData loadObj(const std::filesystem::path& path) { return loadObj(path, kMaxObjFileBytes); }

MeshData loadObj(const std::filesystem::path& path, std::uintmax_t max_bytes) {
    detail::FileBytes file = detail::readWholeFile(path, {.max_bytes = max_bytes, .allow_empty = false, .kind = "OBJ files"});
    if (!file.problem.empty()) fail(path, file.problem);
    const std::string text = std::move(file.text);
    const ObjCounts counts = scanObjText(path, text);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // keep faces whole: one polygon id each
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // ParseFromString ignores mtllib: shadelab takes its material from the preset, not the file.
    if (!reader.ParseFromString(text, std::string(), config)) {
        fail(path, "tinyobjloader could not parse the file: " + reader.Error());
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const auto vertex_count = static_cast<long long>(attrib.vertices.size() / 3);
    const auto normal_count = static_cast<long long>(attrib.normals.size() / 3);
    const auto texcoord_count = static_cast<long long>(attrib.texcoords.size() / 2);
    if (vertex_count != counts.vertices || normal_count != counts.normals || texcoord_count != counts.texcoords) {
        fail(path, "tinyobjloader read " + std::to_string(vertex_count) + " vertices, " +
                       std::to_string(normal_count) + " normals and " + std::to_string(texcoord_count) +
                       " texture coordinates, the file has " + std::to_string(counts.vertices) + ", " +
                       std::to_string(counts.normals) + " and " + std::to_string(counts.texcoords));
    }

    // File normals are used only when every face corner has one; a partly normalled file would
    // otherwise mix two kinds of shading.
    bool all_corners_have_normals = true;
    std::size_t corner_total = 0;
    // Texture coordinates likewise: a face counts as textured when all its corners have vt.
    std::size_t faces_without_uvs = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        corner_total += shape.mesh.indices.size();
        std::size_t offset = 0;
        for (const unsigned char corners_u8 : shape.mesh.num_face_vertices) {
            bool textured = true;
            for (std::size_t i = offset; i < offset + corners_u8 && i < shape.mesh.indices.size(); ++i) {
                textured = textured && shape.mesh.indices[i].texcoord_index >= 0;
            }
            offset += corners_u8;
            if (!textured && corners_u8 >= 3) ++faces_without_uvs;
        }
        for (const tinyobj::index_t& index : shape.mesh.indices) {
            if (index.texcoord_index >= texcoord_count) {
                fail(path, "face texture coordinate index " + std::to_string(index.texcoord_index + 1) +
                               " is out of range (" + std::to_string(texcoord_count) + " texture coordinates)");
            }
            if (index.vertex_index < 0 || index.vertex_index >= vertex_count) {
                fail(path, "face vertex index " + std::to_string(index.vertex_index + 1) + " is out of range (" +
                               std::to_string(vertex_count) + " vertices)");
            }
            if (index.normal_index < 0) {
                all_corners_have_normals = false;
            } else if (index.normal_index >= normal_count) {
                fail(path, "face normal index " + std::to_string(index.normal_index + 1) + " is out of range (" +
                               std::to_string(normal_count) + " normals)");
            }
        }
    }

    const bool has_uvs = faces_without_uvs == 0;

    MeshData mesh;
    mesh.has_uvs = has_uvs;
    mesh.polygons_without_uvs = faces_without_uvs;
    mesh.vertices.reserve(static_cast<std::size_t>(vertex_count));
    mesh.indices.reserve(corner_total * 3 / 2 + 3);
    mesh.triangle_polygon.reserve(corner_total / 2 + 1);
    // Shared vertices: one per distinct (position, normal, texture coordinate) index triple of the
    // file; an index the mesh does not use (no file normals, no uvs) counts as -1.
    struct CornerKey {
        int position, normal, texcoord;
        bool operator==(const CornerKey&) const = default;
    };
    struct CornerHash {
        std::size_t operator()(const CornerKey& k) const {
            const std::uint64_t a = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.position)) << 32) |
                                    static_cast<std::uint32_t>(k.normal);
            return std::hash<std::uint64_t>{}(a) ^ (std::hash<int>{}(k.texcoord) * 0x9e3779b97f4a7c15ull);
        }
    };
    std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertex_of_corner;
    vertex_of_corner.reserve(static_cast<std::size_t>(vertex_count) * 2);
    // The file position of each mesh vertex: computed normals are summed per file position, so a
    // vertex split only for its uv gets the normal of the whole position.
    std::vector<std::uint32_t> position_of_vertex;
    const auto positionAt = [&](int i) {
        const auto k = static_cast<std::size_t>(i) * 3;
        return glm::vec3(attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]);
    };
    const auto normalAt = [&](int i) {
        const auto k = static_cast<std::size_t>(i) * 3;
        const glm::dvec3 n(attrib.normals[k], attrib.normals[k + 1], attrib.normals[k + 2]);
        const double length = glm::length(n);
        return length > 1e-300 ? glm::vec3(n / length) : glm::vec3(0.0f);
    };
    const auto texcoordAt = [&](int i) {
        const auto k = static_cast<std::size_t>(i) * 2;
        return glm::vec2(attrib.texcoords[k], attrib.texcoords[k + 1]);
    };
    const auto vertexFor = [&](const tinyobj::index_t& index) -> std::uint32_t {
        const CornerKey key{index.vertex_index, all_corners_have_normals ? index.normal_index : -1,
                            has_uvs ? index.texcoord_index : -1};
        const auto [it, inserted] = vertex_of_corner.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
            mesh.vertices.push_back({positionAt(key.position),
                                     key.normal >= 0 ? normalAt(key.normal) : glm::vec3(0.0f),
                                     key.texcoord >= 0 ? texcoordAt(key.texcoord) : glm::vec2(0.0f)});
            position_of_vertex.push_back(static_cast<std::uint32_t>(key.position));
        }
        return it->second;
    };

    std::uint32_t polygon = 0;
    std::vector<glm::dvec3> face_points;
    std::vector<std::size_t> corners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (const unsigned char corner_count_u8 : shape.mesh.num_face_vertices) {
            // tinyobjloader stores each face's corner count in an unsigned char.
            const std::size_t corner_count = corner_count_u8;
            if (offset + corner_count > shape.mesh.indices.size()) {
                fail(path, "tinyobjloader returned inconsistent face data");
            }
            const tinyobj::index_t* face = shape.mesh.indices.data() + offset;
            offset += corner_count;
            if (corner_count < 3) continue;
            face_points.clear();
            for (std::size_t i = 0; i < corner_count; ++i) face_points.emplace_back(positionAt(face[i].vertex_index));
            corners.clear();
            triangulatePolygon(face_points, corners);
            for (std::size_t i = 0; i < corners.size(); i += 3) {
                mesh.indices.push_back(vertexFor(face[corners[i]]));
                mesh.indices.push_back(vertexFor(face[corners[i + 1]]));
                mesh.indices.push_back(vertexFor(face[corners[i + 2]]));
                mesh.triangle_polygon.push_back(polygon);
            }
            ++polygon;
        }
    }
    if (mesh.indices.empty()) fail(path, "no faces with 3 or more vertices");
    if (mesh.vertices.size() > std::numeric_limits<std::uint32_t>::max()) fail(path, "too many vertices");
    if (!all_corners_have_normals) computeNormalsPerPosition(mesh, position_of_vertex, static_cast<std::size_t>(vertex_count));
    return mesh;
}

}  // namespace shadelab
