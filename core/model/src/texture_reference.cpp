// texture_reference.cpp — a material's maps for the CPU reference (texture_reference.h).
#include "shadelab/texture_reference.h"

#include "shadelab/texture.h"

namespace shadelab {

MaterialMaps loadMaterialMaps(const Material& material, const ResolvedObjs& resolved) {
    MaterialMaps maps;
    // Nearest and linear maps sample level 0 only, so only trilinear maps pay for the chain.
    auto load = [&](const TextureMap& map, TextureEncoding encoding) {
        TextureImage image = loadTexture(resolved.texture(map.path), encoding, map.path);
        if (referenceFilter(map) == Filter::Trilinear) return buildMipChain(image);
        MipChain chain;
        chain.levels.push_back(std::move(image));
        return chain;
    };
    if (material.diffuse_map) maps.diffuse = load(*material.diffuse_map, TextureEncoding::Srgb);
    if (material.specular_map) maps.specular = load(*material.specular_map, TextureEncoding::Linear);
    return maps;
}

Material materialAt(const Material& material, const MaterialMaps& maps, glm::dvec2 uv, const UvDerivatives& derivatives) {
    Material out = material;
    if (material.diffuse_map && maps.diffuse) {
        const Vec3 d(sampleMap(*material.diffuse_map, *maps.diffuse, uv, derivatives));
        out.ambient = material.ambient * d;
        out.diffuse = material.diffuse * d;
    }
    if (material.specular_map && maps.specular) {
        const Vec3 s(sampleMap(*material.specular_map, *maps.specular, uv, derivatives));
        out.specular = material.specular * s;
    }
    return out;
}

Scene withMapFilterDefault(Scene scene, Filter renderer_default) {
    for (Object& object : scene.objects) {
        for (std::optional<TextureMap>* map : {&object.material.diffuse_map, &object.material.specular_map}) {
            if (*map && !(*map)->filter) (*map)->filter = renderer_default;
        }
    }
    return scene;
}

}  // namespace shadelab
