// ImGui setup (see imgui_texture.h): the only texture the app creates itself.
#include "imgui_texture.h"

#include <GLFW/glfw3.h>  // GL/gl.h: GL 1.1 texture calls, resolved by the explorer's libOpenGL

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace shadelab::app {

ImGuiTexture::~ImGuiTexture() {
    if (id_ != 0) {
        const GLuint id = id_;
        glDeleteTextures(1, &id);
    }
}

ImGuiTexture::ImGuiTexture(ImGuiTexture&& other) noexcept
    : id_(std::exchange(other.id_, 0)), width_(std::exchange(other.width_, 0)), height_(std::exchange(other.height_, 0)) {}

ImGuiTexture& ImGuiTexture::operator=(ImGuiTexture&& other) noexcept {
    if (this != &other) {
        ImGuiTexture old(std::move(*this));
        id_ = std::exchange(other.id_, 0);
        width_ = std::exchange(other.width_, 0);
        height_ = std::exchange(other.height_, 0);
    }
    return *this;
}

void ImGuiTexture::upload(std::span<const std::uint8_t> rgba, int width, int height) {
    if (width <= 0 || height <= 0 ||
        rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u) {
        throw std::invalid_argument("ImGuiTexture::upload: " + std::to_string(rgba.size()) + " bytes do not make a " +
                                    std::to_string(width) + "x" + std::to_string(height) + " RGBA image");
    }
    if (id_ == 0) {
        GLuint id = 0;
        glGenTextures(1, &id);
        id_ = id;
    }
    // Keep the binding ImGui's backend may rely on (it binds its own texture per draw command anyway).
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    GLint previous_alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &previous_alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, previous_alignment);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    width_ = width;
    height_ = height;
}

ImTextureID ImGuiTexture::imguiId() const {
    // The OpenGL3 backend stores GL texture names in ImTextureID (a void* in 1.86).
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(id_));
}

}  // namespace shadelab::app
