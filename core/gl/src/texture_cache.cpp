// texture_cache.cpp — loading, uploading and binding the materials' maps (texture_cache.h).
#include "texture_cache.h"

namespace shadelab::gl {

TextureBinding TextureCache::get(const TextureMap& map, const std::filesystem::path& file, TextureEncoding encoding,
                                 Filter default_filter, float max_anisotropy) {
    const TextureSampling wanted{map.wrap, filterOf(map, default_filter), max_anisotropy};
    for (auto& cached : textures_) {
        if (cached->file == file && cached->encoding == encoding) return {cached.get(), wanted};
    }
    auto cached = std::make_unique<CachedTexture>();
    cached->file = file;
    cached->encoding = encoding;
    cached->texture = Texture2D::upload(loadTexture(file, encoding, map.path), wanted);
    cached->sampling = wanted;
    textures_.push_back(std::move(cached));
    return {textures_.back().get(), wanted};
}

void TextureCache::bind(unsigned unit, const TextureBinding& binding) {
    CachedTexture& cached = *binding.texture;
    const TextureSampling& s = binding.sampling;
    // The unit first: setSampling binds the texture to the active unit and unbinds it after, so with
    // another unit active it would take away that unit's map (the diffuse map on unit 0 when the
    // specular map's sampling changes).
    glActiveTexture(GL_TEXTURE0 + unit);
    if (cached.sampling.wrap != s.wrap || cached.sampling.filter != s.filter ||
        cached.sampling.max_anisotropy != s.max_anisotropy) {
        cached.texture.setSampling(s);
        cached.sampling = s;
    }
    glBindTexture(GL_TEXTURE_2D, cached.texture.id());
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace shadelab::gl
