// texture_reference.h — a material's texture maps for the CPU reference: loaded and filtered in double.
//
// Contract: the texturing rule of docs/textures.md. At a surface point with mesh uv `uv`, the
// material's colours become k_a' = D * k_a, k_d' = D * k_d (D: the diffuse map's texel, decoded from
// sRGB on load) and k_s' = S * k_s (S: the specular map's texel, linear), channel by channel, and the
// reference lights the point with them (shadeReference with materialAt's result). The texels are the
// float values a GPU upload gets; sampleMap filters them in double (decode first, then filter).
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"
#include "shadelab/texture_sampler.h"

#include <glm/vec2.hpp>

#include <optional>

namespace shadelab {

struct MaterialMaps {
    std::optional<MipChain> diffuse;   // present exactly when the material has that map
    std::optional<MipChain> specular;
};

// Loads the material's maps (paths through resolved.texture). Throws TextureError naming the file.
MaterialMaps loadMaterialMaps(const Material& material, const ResolvedObjs& resolved = {});

// The material with its maps applied at `uv` (derivatives: for trilinear maps; see sampleMap). Without
// maps, `material` itself.
Material materialAt(const Material& material, const MaterialMaps& maps, glm::dvec2 uv,
                    const UvDerivatives& derivatives = {});

// `scene` with every texture map that names no filter given `renderer_default`: the filter the
// renderer that drew the scene gives such a map (Renderer::defaultFilter, linear on a software
// rasteriser), so that the reference samples each map as that renderer did. Maps that name a filter
// keep it.
Scene withMapFilterDefault(Scene scene, Filter renderer_default);

}  // namespace shadelab
