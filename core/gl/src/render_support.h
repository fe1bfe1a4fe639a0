// render_support.h — the renderer's GL plumbing: uniform buffers that skip unchanged uploads,
// offscreen targets, and the saved GL state draw() restores (private to core/gl).
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace shadelab::gl {

template <typename T>
std::span<const std::byte> bytesOf(const T& value) {
    return std::as_bytes(std::span<const T>(&value, 1));
}
template <typename T>
std::span<const std::byte> bytesOf(const std::vector<T>& values) {
    return std::as_bytes(std::span<const T>(values));
}

// A uniform buffer holding one block per object, each at a multiple of `stride` bytes (the block size
// rounded up to GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT), bound per draw with glBindBufferRange. It
// remembers the bytes it holds, so an unchanged frame sends nothing.
class UniformArray {
public:
    // Returns true when it uploaded.
    template <typename Block>
    bool update(const std::vector<Block>& blocks) {
        block_size_ = sizeof(Block);
        stride_ = alignedStride(sizeof(Block));
        std::vector<std::byte> bytes(stride_ * blocks.size());
        for (std::size_t i = 0; i < blocks.size(); ++i) {
            const auto one = bytesOf(blocks[i]);
            std::copy(one.begin(), one.end(), bytes.begin() + static_cast<std::ptrdiff_t>(i * stride_));
        }
        return upload(bytes);
    }
    void bind(GLuint binding, std::size_t index) const;

private:
    static std::size_t alignedStride(std::size_t size);
    bool upload(const std::vector<std::byte>& bytes);
    gl::Buffer buffer_;
    std::size_t capacity_ = 0;
    std::size_t block_size_ = 0;
    std::size_t stride_ = 0;
    std::vector<std::byte> contents_;
};

// An offscreen float target: one RGBA32F colour texture (four for the debug outputs) plus depth.
struct RenderTarget {
    int width = 0;
    int height = 0;
    int color_count = 0;
    gl::Framebuffer framebuffer;
    std::array<gl::Texture2D, 5> colors;  // debug renders: colour, position, normal, polygon, uv
    gl::Renderbuffer depth;
};
void ensureTarget(std::optional<RenderTarget>& target, int width, int height, int color_count);

// Throws std::invalid_argument for a size outside 1..GL_MAX_RENDERBUFFER_SIZE.
void requireSize(int width, int height);

// The GL state draw() changes and restores for the caller (an ImGui backend relies on these).
class SavedState {
public:
    SavedState();
    ~SavedState();
    SavedState(const SavedState&) = delete;
    SavedState& operator=(const SavedState&) = delete;

private:
    GLint program_ = 0, vertex_array_ = 0, array_buffer_ = 0, front_face_ = GL_CCW, cull_face_mode_ = GL_BACK;
    std::array<GLint, 4> viewport_{}, scissor_{};
    std::array<GLfloat, 4> clear_color_{};
    GLboolean depth_mask_ = GL_TRUE, scissor_test_ = GL_FALSE, depth_test_ = GL_FALSE, cull_face_ = GL_FALSE,
              blend_ = GL_FALSE, program_point_size_ = GL_FALSE;
};

// Restores the framebuffer bindings after an offscreen render.
class SavedFramebuffer {
public:
    SavedFramebuffer();
    ~SavedFramebuffer();
    SavedFramebuffer(const SavedFramebuffer&) = delete;
    SavedFramebuffer& operator=(const SavedFramebuffer&) = delete;

private:
    GLint draw_ = 0, read_ = 0;
};

}  // namespace shadelab::gl
