#include "imgui_texture.h"

#include "shadelab/gl_api.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace shadelab::app {

void ImGuiTexture::upload(std::span<const std::uint8_t> rgba, int width, int height) {
    if (width <= 0 || height <= 0 ||
        rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u) {
        throw std::invalid_argument("ImGuiTexture::upload: " + std::to_string(rgba.size()) + " bytes do not make a " +
                                    std::to_string(width) + "x" + std::to_string(height) + " RGBA image");
    }
    // Keep the binding ImGui's backend may rely on (it binds its own texture per draw command anyway).
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    if (!valid() || width != width_ || height != height_) {
        texture_ = gl::Texture2D::create(GL_RGBA8, width, height);  // nearest filtering, clamped
        width_ = width;
        height_ = height;
    }
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    GLint previous_alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &previous_alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, previous_alignment);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
}

ImTextureID ImGuiTexture::imguiId() const {
    // The OpenGL3 backend stores GL texture names in ImTextureID (a void* in 1.86).
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_.id()));
}

}  // namespace shadelab::app
