// materials.cpp — the classic OpenGL material table and the lecture's material rules.
//
// Sources (values copied digit for digit, not rounded):
//  * The 24 base entries: the OpenGL teapots.c demo (Silicon Graphics, 1994, Mark J. Kilgard), as
//    tabulated on http://devernay.free.fr/cours/opengl/materials.html ("OpenGL/VRML Materials"). That
//    table gives shininess as a fraction of 128; it is multiplied here (exact in double, since 128 is
//    a power of two: 0.4 * 128.0 is the double nearest 51.2).
//  * The polished metals: McReynolds & Blythe, "Advanced Graphics Programming Using OpenGL" (SIGGRAPH
//    '99 course notes, section "Materials"), where shininess is already given on the 0..128 scale.
//    That table has polished bronze, copper, gold and silver; it has no polished brass, so none is
//    listed here (inventing values would defeat the point of a published table).
#include "shadelab/materials.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

constexpr double kTableShininessScale = 128.0;  // the teapots table lists shininess / 128

// Aggregate initialisation keeps each row on one line, in the published column order:
// ambient, diffuse, specular, shininess (the table has no texture maps).
NamedMaterial entry(std::string_view name, Vec3 ambient, Vec3 diffuse, Vec3 specular, double shininess) {
    return {name, Material{ambient, diffuse, specular, shininess, Material{}.roughness, {}, {}}};
}

const std::array<NamedMaterial, 28>& table() {
    constexpr double s = kTableShininessScale;
    static const std::array<NamedMaterial, 28> kTable{{
        // --- teapots.c / devernay.free.fr, in that table's order ---
        entry("emerald", {0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568}, {0.633, 0.727811, 0.633}, 0.6 * s),
        entry("jade", {0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63}, {0.316228, 0.316228, 0.316228}, 0.1 * s),
        entry("obsidian", {0.05375, 0.05, 0.06625}, {0.18275, 0.17, 0.22525}, {0.332741, 0.328634, 0.346435},
              0.3 * s),
        entry("pearl", {0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829}, {0.296648, 0.296648, 0.296648}, 0.088 * s),
        entry("ruby", {0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136}, {0.727811, 0.626959, 0.626959},
              0.6 * s),
        entry("turquoise", {0.1, 0.18725, 0.1745}, {0.396, 0.74151, 0.69102}, {0.297254, 0.30829, 0.306678},
              0.1 * s),
        entry("brass", {0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
              {0.992157, 0.941176, 0.807843}, 0.21794872 * s),
        entry("bronze", {0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144}, {0.393548, 0.271906, 0.166721}, 0.2 * s),
        entry("chrome", {0.25, 0.25, 0.25}, {0.4, 0.4, 0.4}, {0.774597, 0.774597, 0.774597}, 0.6 * s),
        entry("copper", {0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828}, {0.256777, 0.137622, 0.086014},
              0.1 * s),
        entry("gold", {0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065},
              0.4 * s),
        entry("silver", {0.19225, 0.19225, 0.19225}, {0.50754, 0.50754, 0.50754}, {0.508273, 0.508273, 0.508273},
              0.4 * s),
        entry("black plastic", {0.0, 0.0, 0.0}, {0.01, 0.01, 0.01}, {0.50, 0.50, 0.50}, 0.25 * s),
        entry("cyan plastic", {0.0, 0.1, 0.06}, {0.0, 0.50980392, 0.50980392}, {0.50196078, 0.50196078, 0.50196078},
              0.25 * s),
        entry("green plastic", {0.0, 0.0, 0.0}, {0.1, 0.35, 0.1}, {0.45, 0.55, 0.45}, 0.25 * s),
        entry("red plastic", {0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {0.7, 0.6, 0.6}, 0.25 * s),
        entry("white plastic", {0.0, 0.0, 0.0}, {0.55, 0.55, 0.55}, {0.70, 0.70, 0.70}, 0.25 * s),
        entry("yellow plastic", {0.0, 0.0, 0.0}, {0.5, 0.5, 0.0}, {0.60, 0.60, 0.50}, 0.25 * s),
        entry("black rubber", {0.02, 0.02, 0.02}, {0.01, 0.01, 0.01}, {0.4, 0.4, 0.4}, 0.078125 * s),
        entry("cyan rubber", {0.0, 0.05, 0.05}, {0.4, 0.5, 0.5}, {0.04, 0.7, 0.7}, 0.078125 * s),
        entry("green rubber", {0.0, 0.05, 0.0}, {0.4, 0.5, 0.4}, {0.04, 0.7, 0.04}, 0.078125 * s),
        entry("red rubber", {0.05, 0.0, 0.0}, {0.5, 0.4, 0.4}, {0.7, 0.04, 0.04}, 0.078125 * s),
        entry("white rubber", {0.05, 0.05, 0.05}, {0.5, 0.5, 0.5}, {0.7, 0.7, 0.7}, 0.078125 * s),
        entry("yellow rubber", {0.05, 0.05, 0.0}, {0.5, 0.5, 0.4}, {0.7, 0.7, 0.04}, 0.078125 * s),
        // --- McReynolds & Blythe, polished metals (shininess already on the 0..128 scale) ---
        entry("polished bronze", {0.25, 0.148, 0.06475}, {0.4, 0.2368, 0.1036}, {0.774597, 0.458561, 0.200621}, 76.8),
        entry("polished copper", {0.2295, 0.08825, 0.0275}, {0.5508, 0.2118, 0.066}, {0.580594, 0.223257, 0.0695701},
              51.2),
        entry("polished gold", {0.24725, 0.2245, 0.0645}, {0.34615, 0.3143, 0.0903}, {0.797357, 0.723991, 0.208006},
              83.2),
        entry("polished silver", {0.23125, 0.23125, 0.23125}, {0.2775, 0.2775, 0.2775},
              {0.773911, 0.773911, 0.773911}, 89.6),
    }};
    return kTable;
}

}  // namespace

std::span<const NamedMaterial> materialLibrary() { return table(); }

std::optional<Material> findMaterial(std::string_view name) {
    for (const NamedMaterial& named : table())
        if (named.name == name) return named.material;
    return std::nullopt;
}

Material linkAmbientToDiffuse(Material m) {
    m.ambient = m.diffuse;
    return m;
}

Material makeMetal(Material m) {
    m.specular = m.diffuse;  // the highlight takes the material's colour
    return m;
}

Material makePlastic(Material m, double grey) {
    if (!(grey >= 0.0) || !std::isfinite(grey))
        throw std::invalid_argument("makePlastic: grey must be a finite value >= 0, got " + std::to_string(grey));
    m.specular = Vec3{grey};  // the highlight takes the light's colour
    return m;
}

}  // namespace shadelab
