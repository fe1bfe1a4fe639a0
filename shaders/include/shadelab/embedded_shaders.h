// embedded_shaders.h — the GLSL files of shaders/, embedded at build time (shaders/CMakeLists.txt).
#pragma once

#include <span>
#include <string_view>

namespace shadelab {

struct EmbeddedShaderFile {
    std::string_view name;  // file name inside shaders/, e.g. "surface.frag"
    std::string_view text;  // the file's contents
};

std::span<const EmbeddedShaderFile> embeddedShaderFiles();
// The contents of shaders/<name>, or an empty view when there is no such file.
std::string_view embeddedShader(std::string_view name);

}  // namespace shadelab
