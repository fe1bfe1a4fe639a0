// render_support.cpp — uniform arrays, offscreen targets and saved GL state (render_support.h).
#include "render_support.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace shadelab::gl {
namespace {
void setCapability(GLenum capability, GLboolean on) { on ? glEnable(capability) : glDisable(capability); }
}  // namespace

std::size_t UniformArray::alignedStride(std::size_t size) {
    GLint alignment = 0;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const auto a = static_cast<std::size_t>(std::max(alignment, 1));
    return (size + a - 1) / a * a;
}

bool UniformArray::upload(const std::vector<std::byte>& bytes) {
    // Vector equality rather than memcmp: a scene that draws no object uploads no bytes, and memcmp
    // must not be handed the null data() of an empty vector.
    if (buffer_ && contents_ == bytes) return false;
    if (!buffer_ || bytes.size() > capacity_) {
        buffer_ = gl::Buffer::create();
        buffer_.setData(GL_UNIFORM_BUFFER, bytes, GL_DYNAMIC_DRAW);
        capacity_ = bytes.size();
    } else {
        buffer_.setSubData(GL_UNIFORM_BUFFER, 0, bytes);
    }
    contents_ = bytes;
    return true;
}

void UniformArray::bind(GLuint binding, std::size_t index) const {
    glBindBufferRange(GL_UNIFORM_BUFFER, binding, buffer_.id(), static_cast<GLintptr>(index * stride_),
                      static_cast<GLsizeiptr>(block_size_));
}

void ensureTarget(std::optional<RenderTarget>& target, int width, int height, int color_count) {
    if (target && target->width == width && target->height == height && target->color_count == color_count) return;
    RenderTarget t;
    t.width = width;
    t.height = height;
    t.color_count = color_count;
    t.framebuffer = gl::Framebuffer::create();
    for (int i = 0; i < color_count; ++i) {
        t.colors[i] = gl::Texture2D::create(GL_RGBA32F, width, height);
        t.framebuffer.attach(GL_COLOR_ATTACHMENT0 + i, t.colors[i]);
    }
    t.depth = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, width, height);
    t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.depth);
    t.framebuffer.checkComplete();
    target = std::move(t);
}

void requireSize(int width, int height) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                    ": each side must be in 1.." + std::to_string(max_size));
}

SavedState::SavedState() {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
    glGetIntegerv(GL_VIEWPORT, viewport_.data());
    glGetIntegerv(GL_SCISSOR_BOX, scissor_.data());
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear_color_.data());
    glGetIntegerv(GL_FRONT_FACE, &front_face_);
    glGetIntegerv(GL_CULL_FACE_MODE, &cull_face_mode_);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
    scissor_test_ = glIsEnabled(GL_SCISSOR_TEST);
    depth_test_ = glIsEnabled(GL_DEPTH_TEST);
    cull_face_ = glIsEnabled(GL_CULL_FACE);
    blend_ = glIsEnabled(GL_BLEND);
    program_point_size_ = gl_profile::kHasProgramPointSizeSwitch && glIsEnabled(GL_PROGRAM_POINT_SIZE);
}
SavedState::~SavedState() {
    glUseProgram(static_cast<GLuint>(program_));
    glBindVertexArray(static_cast<GLuint>(vertex_array_));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glScissor(scissor_[0], scissor_[1], scissor_[2], scissor_[3]);
    glClearColor(clear_color_[0], clear_color_[1], clear_color_[2], clear_color_[3]);
    glFrontFace(static_cast<GLenum>(front_face_));
    glCullFace(static_cast<GLenum>(cull_face_mode_));
    glDepthMask(depth_mask_);
    setCapability(GL_SCISSOR_TEST, scissor_test_);
    setCapability(GL_DEPTH_TEST, depth_test_);
    setCapability(GL_CULL_FACE, cull_face_);
    setCapability(GL_BLEND, blend_);
    if (gl_profile::kHasProgramPointSizeSwitch) setCapability(GL_PROGRAM_POINT_SIZE, program_point_size_);
}
SavedFramebuffer::SavedFramebuffer() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
}
SavedFramebuffer::~SavedFramebuffer() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
}
}  // namespace shadelab::gl
