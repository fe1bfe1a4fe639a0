// materials.h — the classic OpenGL material table and the lecture's material rules.
//
// Values: McReynolds & Blythe, "Advanced Graphics Programming Using OpenGL" (the table reproduced in
// many OpenGL texts, e.g. devernay.free.fr/cours/opengl/materials.html). The table lists shininess as
// a fraction of 128; here it is already multiplied (gold: 0.4 -> 51.2). The polished metals (bronze,
// copper, gold, silver) come from McReynolds & Blythe's own table; it has no polished brass, so the
// library has none. 28 entries: the 24 teapots/devernay entries in that table's order, then the 4
// polished metals.
#pragma once

#include "shadelab/scene.h"

#include <optional>
#include <span>
#include <string_view>

namespace shadelab {

struct NamedMaterial {
    std::string_view name;  // lower-case, e.g. "gold", "polished gold", "red plastic"
    Material material;
};

// Every entry of the table, in the table's order.
std::span<const NamedMaterial> materialLibrary();
std::optional<Material> findMaterial(std::string_view name);

// The lecture's rules ("usually k_a = k_d"; "metals: k_s = k_d"; "plastics: grey k_s").
Material linkAmbientToDiffuse(Material m);               // k_a := k_d
Material makeMetal(Material m);                          // k_s := k_d
Material makePlastic(Material m, double grey = 0.5);     // k_s := (grey, grey, grey); throws
                                                         // std::invalid_argument for grey < 0 or NaN/inf

// The lecture's shininess ranges: metals 100-200, plastics 5-10.
inline constexpr double kPlasticShininessMin = 5.0, kPlasticShininessMax = 10.0;
inline constexpr double kMetalShininessMin = 100.0, kMetalShininessMax = 200.0;

}  // namespace shadelab
