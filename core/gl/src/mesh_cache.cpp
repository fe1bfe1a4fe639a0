// mesh_cache.cpp — building, uploading and sharing the objects' meshes (mesh_cache.h).
#include "mesh_cache.h"

#include "face_culling.h"
#include "render_support.h"
#include "shadelab/gl_interface.h"
#include "shadelab/mesh_fit.h"

#include <algorithm>

namespace shadelab::gl {
namespace {

// A vertex of the flat-expanded mesh: every vertex of a polygon carries the polygon's normal,
// centroid and id, so the vertex stage lights the polygon identically at each of them.
struct FlatVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 face_centroid;
    std::uint32_t polygon_id;
    glm::vec2 uv;  // per vertex: textures are sampled per pixel in flat shading too
};
static_assert(sizeof(FlatVertex) == 48);

void enableFloatAttribute(GLuint location, GLsizei stride, std::size_t offset, GLint components = 3) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
}

GpuMesh uploadIndexed(const MeshData& mesh) {
    GpuMesh gpu;
    gpu.vertex_array = gl::VertexArray::create();
    glBindVertexArray(gpu.vertex_array.id());
    gpu.vertices = gl::Buffer::create();
    gpu.vertices.setData(GL_ARRAY_BUFFER, bytesOf(mesh.vertices), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
    enableFloatAttribute(gl_interface::kAttribPosition, stride, offsetof(Vertex, position));
    enableFloatAttribute(gl_interface::kAttribNormal, stride, offsetof(Vertex, normal));
    enableFloatAttribute(gl_interface::kAttribUv, stride, offsetof(Vertex, uv), 2);
    gpu.indices = gl::Buffer::create();
    gpu.indices.setData(GL_ELEMENT_ARRAY_BUFFER, bytesOf(mesh.indices), GL_STATIC_DRAW);  // recorded in the VAO
    glBindVertexArray(0);
    gpu.vertex_count = static_cast<GLsizei>(mesh.vertices.size());
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    return gpu;
}

GpuMesh uploadFlat(const MeshData& mesh) {
    const FlatMesh flat = expandFlat(mesh);
    std::vector<FlatVertex> vertices(flat.mesh.vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i] = {flat.mesh.vertices[i].position, flat.mesh.vertices[i].normal, flat.face_centroid[i],
                       flat.mesh.triangle_polygon[i / 3], flat.mesh.vertices[i].uv};
    }
    GpuMesh gpu;
    gpu.vertex_array = gl::VertexArray::create();
    glBindVertexArray(gpu.vertex_array.id());
    gpu.vertices = gl::Buffer::create();
    gpu.vertices.setData(GL_ARRAY_BUFFER, bytesOf(vertices), GL_STATIC_DRAW);
    constexpr auto stride = static_cast<GLsizei>(sizeof(FlatVertex));
    enableFloatAttribute(gl_interface::kAttribPosition, stride, offsetof(FlatVertex, position));
    enableFloatAttribute(gl_interface::kAttribNormal, stride, offsetof(FlatVertex, normal));
    enableFloatAttribute(gl_interface::kAttribFaceCentroid, stride, offsetof(FlatVertex, face_centroid));
    enableFloatAttribute(gl_interface::kAttribUv, stride, offsetof(FlatVertex, uv), 2);
    glEnableVertexAttribArray(gl_interface::kAttribPolygonId);
    glVertexAttribIPointer(gl_interface::kAttribPolygonId, 1, GL_UNSIGNED_INT, stride,
                           reinterpret_cast<const void*>(offsetof(FlatVertex, polygon_id)));
    glBindVertexArray(0);
    gpu.vertex_count = static_cast<GLsizei>(vertices.size());
    return gpu;
}

}  // namespace

CachedMesh& MeshCache::get(const MeshDesc& desc, const std::filesystem::path& obj) {
    for (auto& cached : meshes_) {
        if (cached->desc == desc && cached->obj == obj) {
            cached->last_used = frame_;
            return *cached;
        }
    }
    MeshData built = buildObjectMesh(desc, obj);  // throws MeshError; the cache stays as it was
    if (built.triangleCount() == 0) throw MeshError("mesh has no triangles");
    auto cached = std::make_unique<CachedMesh>();
    cached->desc = desc;
    cached->obj = obj;
    cached->mesh = std::move(built);
    cached->bounds = boundingSphere(cached->mesh);
    cached->closed = isClosedOutward(cached->mesh);
    // Every vertex of the spheres lies on the unit sphere and the cube's faces are planar: their
    // surfaces are convex (and stay so under the affine model matrix). OBJ files are not assumed to be.
    cached->convex = desc.shape == MeshShape::Sphere || desc.shape == MeshShape::Icosphere || desc.shape == MeshShape::Cube;
    cached->last_used = frame_;
    meshes_.push_back(std::move(cached));
    return *meshes_.back();
}

const GpuMesh& MeshCache::gpu(CachedMesh& mesh, bool flat, std::uint64_t& uploads) {
    std::optional<GpuMesh>& slot = flat ? mesh.flat : mesh.indexed;
    if (!slot) {
        slot = flat ? uploadFlat(mesh.mesh) : uploadIndexed(mesh.mesh);
        ++uploads;
    }
    return *slot;
}

const GpuMesh& MeshCache::wireframe(CachedMesh& mesh, std::uint64_t& uploads) {
    const GpuMesh& indexed = gpu(mesh, false, uploads);
    if (!mesh.wireframe_array) {
        const std::vector<MeshEdge> edges = polygonEdges(mesh.mesh);
        std::vector<std::uint32_t> indices;
        indices.reserve(2 * edges.size());
        for (const MeshEdge& e : edges) {
            indices.push_back(e.a);
            indices.push_back(e.b);
        }
        mesh.wireframe_array = gl::VertexArray::create();
        glBindVertexArray(mesh.wireframe_array.id());
        glBindBuffer(GL_ARRAY_BUFFER, indexed.vertices.id());
        enableFloatAttribute(gl_interface::kAttribPosition, static_cast<GLsizei>(sizeof(Vertex)), offsetof(Vertex, position));
        mesh.wireframe_indices = gl::Buffer::create();
        mesh.wireframe_indices.setData(GL_ELEMENT_ARRAY_BUFFER, bytesOf(indices), GL_STATIC_DRAW);  // in the VAO
        glBindVertexArray(0);
        mesh.wireframe_index_count = static_cast<GLsizei>(indices.size());
    }
    return indexed;
}

void MeshCache::beginFrame() {
    ++frame_;
    std::erase_if(meshes_, [&](const std::unique_ptr<CachedMesh>& m) { return frame_ - m->last_used > kKeepFrames; });
}

}  // namespace shadelab::gl
