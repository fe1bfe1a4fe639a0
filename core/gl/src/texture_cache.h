// texture_cache.h — the GPU textures of the materials' maps, each file loaded once per encoding and
// shared by every object that uses it (private to core/gl).
//
// Contract: get() reads and decodes a file on first use (texture.h; throws TextureError naming the
// file as the map wrote it) and uploads it as RGBA32F, exactly the texels the CPU reference samples.
// bind() applies the map's wrap and filter (only when they differ from the texture's current state,
// so two objects may share a file with different filters) and binds it to a texture unit.
#pragma once

#include "shadelab/gl_api.h"
#include "shadelab/gl_objects.h"
#include "shadelab/texture.h"
#include "shadelab/texture_map.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace shadelab::gl {

struct CachedTexture {
    std::filesystem::path file;  // resolved
    TextureEncoding encoding = TextureEncoding::Srgb;
    Texture2D texture;
    TextureSampling sampling;    // the state the texture has now
};

// What one draw samples: the texture and the sampling its map asks for.
struct TextureBinding {
    CachedTexture* texture = nullptr;
    TextureSampling sampling;
};

class TextureCache {
public:
    // `default_filter`: the renderer's filter for a map that names none (Renderer::defaultFilter);
    // `max_anisotropy`: RenderOptions::max_anisotropy, applied to trilinear maps only.
    TextureBinding get(const TextureMap& map, const std::filesystem::path& file, TextureEncoding encoding,
                       Filter default_filter, float max_anisotropy);
    // glActiveTexture(unit), sampling applied, texture bound; leaves GL_TEXTURE0 active.
    static void bind(unsigned unit, const TextureBinding& binding);

private:
    std::vector<std::unique_ptr<CachedTexture>> textures_;
};

}  // namespace shadelab::gl
