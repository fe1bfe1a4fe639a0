// imgui_texture.h — an RGBA8 picture handed to Dear ImGui as a texture, for ImGui::Image (the compare
// view's |A − B| heat map).
//
// This is the one place in app/ that creates a GL object. It is part of the ImGui setup, like the
// font atlas the ImGui OpenGL3 backend uploads: the renderer (core/) has no API to display an image
// inside an ImGui window, and the project's rule is "no raw GL in app/ beyond window and ImGui
// setup". The texture uses only GL 1.1 calls (glGenTextures, glTexImage2D, ...), which every core
// context offers.
//
// Contract: the GL context that was current at upload() must be current for every call and for the
// destructor. Move-only. An empty ImGuiTexture (nothing uploaded) has id 0 and valid() false.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <span>

namespace shadelab::app {

class ImGuiTexture {
public:
    ImGuiTexture() = default;
    ~ImGuiTexture();
    ImGuiTexture(ImGuiTexture&& other) noexcept;
    ImGuiTexture& operator=(ImGuiTexture&& other) noexcept;
    ImGuiTexture(const ImGuiTexture&) = delete;
    ImGuiTexture& operator=(const ImGuiTexture&) = delete;

    // Replaces the texture's contents with `rgba` (width*height*4 bytes, top row first, as ImGui's
    // UV (0,0) is the top-left corner). Throws std::invalid_argument for a size that does not match.
    // Nearest-neighbour filtering: each difference pixel stays a crisp square when enlarged.
    void upload(std::span<const std::uint8_t> rgba, int width, int height);

    bool valid() const { return id_ != 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    // What ImGui::Image takes (the OpenGL3 backend reads it as a GL texture name).
    ImTextureID imguiId() const;

private:
    unsigned int id_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace shadelab::app
