// imgui_texture.h — an RGBA8 picture handed to Dear ImGui as a texture, for ImGui::Image and draw
// lists (the |A − B| heat map, the false-colour views).
//
// The texture is the core's move-only Texture2D (shadelab/gl_objects.h), so the app creates no GL
// object of its own: the renderer (core/) has no API to display an image inside an ImGui window, and
// ImGui's OpenGL3 backend draws any GL texture name it is given.
//
// Contract: the GL context that was current at upload() must be current for every call and for the
// destructor, and the core's GL functions must be loaded for it (a Renderer was created on it).
// Move-only. An empty ImGuiTexture (nothing uploaded) has id 0 and valid() false.
#pragma once

#include "shadelab/gl_objects.h"

#include <imgui.h>

#include <cstdint>
#include <span>

namespace shadelab::app {

class ImGuiTexture {
public:
    // Replaces the texture's contents with `rgba` (width*height*4 bytes, top row first, as ImGui's
    // UV (0,0) is the top-left corner). Throws std::invalid_argument for a size that does not match.
    // Nearest-neighbour filtering: each difference pixel stays a crisp square when enlarged.
    void upload(std::span<const std::uint8_t> rgba, int width, int height);

    bool valid() const { return texture_.id() != 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    // What ImGui::Image takes (the OpenGL3 backend reads it as a GL texture name).
    ImTextureID imguiId() const;

private:
    gl::Texture2D texture_;
    int width_ = 0, height_ = 0;
};

}  // namespace shadelab::app
