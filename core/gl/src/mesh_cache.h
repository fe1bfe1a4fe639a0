// mesh_cache.h — the GPU meshes of a scene's objects, one per distinct (MeshDesc, OBJ path), so 256
// spheres of the same description share one vertex buffer (private to core/gl).
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "shadelab/mesh.h"
#include "shadelab/scene.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace shadelab::gl {

struct GpuMesh {
    gl::VertexArray vertex_array;
    gl::Buffer vertices;
    gl::Buffer indices;  // empty for the flat (non-indexed) mesh
    GLsizei vertex_count = 0;
    GLsizei index_count = 0;
};

// One built mesh (buildObjectMesh: fit applied) and what the renderer derives from it. The GPU
// buffers are uploaded on first use, the indexed and the flat-expanded one separately.
struct CachedMesh {
    MeshDesc desc;
    std::filesystem::path obj;
    MeshData mesh;
    BoundingSphere bounds;  // object space
    bool closed = false;    // isClosedOutward(mesh)
    bool convex = false;    // a built-in shape convex by construction (sphere, icosphere, cube)
    std::optional<GpuMesh> indexed;
    std::optional<GpuMesh> flat;
    // The wireframe's GL_LINES over the indexed vertex buffer (built on first use).
    gl::VertexArray wireframe_array;
    gl::Buffer wireframe_indices;
    GLsizei wireframe_index_count = 0;
    std::uint64_t last_used = 0;  // MeshCache's frame counter
};

class MeshCache {
public:
    // The mesh for (desc, obj), built when missing. Throws MeshError when it cannot be built (or has
    // no triangles); the cache is unchanged then.
    CachedMesh& get(const MeshDesc& desc, const std::filesystem::path& obj);
    // The GPU buffers of `mesh`, uploaded on first use; counts uploads in `uploads`.
    const GpuMesh& gpu(CachedMesh& mesh, bool flat, std::uint64_t& uploads);
    const GpuMesh& wireframe(CachedMesh& mesh, std::uint64_t& uploads);  // the line VAO lives in `mesh`
    // Starts a frame: meshes not used for kKeepFrames frames are released (an edited scene keeps its
    // neighbours' meshes a while, so switching back does not rebuild).
    void beginFrame();
    std::size_t size() const { return meshes_.size(); }

private:
    static constexpr std::uint64_t kKeepFrames = 120;
    std::vector<std::unique_ptr<CachedMesh>> meshes_;
    std::uint64_t frame_ = 0;
};

}  // namespace shadelab::gl
