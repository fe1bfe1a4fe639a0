#include "shadelab/lighting_models.h"

#include "shadelab/reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

// (s+2)/(2 pi): the Phong lobe (r.v)^s times n.l integrates to 1 over the hemisphere at r = n.
double phongEnergy(double s) { return (s + 2.0) / (2.0 * std::numbers::pi); }
// (s+8)/(8 pi): the usual approximation of the Blinn-Phong factor (lighting-conventions note: 7.5 %
// high at s = 8, 0.2 % at s = 1024).
double blinnPhongEnergy(double s) { return (s + 8.0) / (8.0 * std::numbers::pi); }

double phongBase(const LobeGeometry& g) { return g.r_dot_v; }
double phongLobe(const LobeGeometry& g, SpecularApprox approx, const Material& m) {
    return specularPower(approx, g.r_dot_v, m.shininess);
}
double blinnPhongBase(const LobeGeometry& g) { return g.n_dot_h; }
// Outside the lecture's n.v gate l = -v gets through; the lobe is defined as 0 there (normalize(0)
// would be NaN in GLSL), shininess 0 included.
double blinnPhongLobe(const LobeGeometry& g, SpecularApprox approx, const Material& m) {
    return g.half_defined ? specularPower(approx, g.n_dot_h, m.shininess) : 0.0;
}

// Where n.l and n.v are both a rounding away from 0 the visibility's 4 (n.l)(n.v) would divide a
// finite G by almost 0; the shaders' MICROFACET_MIN_DENOMINATOR (lighting.glsl) is the same bound.
constexpr double kMinVisibilityDenominator = 1e-12;

// The microfacet lobe D V (n.l) of `terms` at alpha = r^2, 0 outside n.l > 0 and n.v > 0 (the models'
// own gate, under every convention; it also rules out l = -v, so h exists).
double microfacetLobe(const MicrofacetTerms& terms, const LobeGeometry& g, const Material& m) {
    if (!(g.n_dot_l > 0.0 && g.n_dot_v > 0.0) || !g.half_defined) return 0.0;
    if (!(m.roughness > 0.0) || !std::isfinite(m.roughness)) return 0.0;  // invalid: no lobe
    const double alpha = m.roughness * m.roughness;
    return terms.distribution(g.n_dot_h, alpha) * terms.visibility(g, alpha) * g.n_dot_l;
}

// Beckmann: exp(((n.h)^2 - 1) / (alpha^2 (n.h)^2)) / (pi alpha^2 (n.h)^4), 0 for n.h <= 0. Below
// (n.h)^2 = 1e-8 the exponential is below exp(-1e8) for every alpha <= 1, 0 in double, while (n.h)^4
// may underflow to 0 and make it 0/0; it is 0 there (model_cook_torrance.glsl makes the same cut).
double beckmannDistribution(double c, double alpha) {
    const double c2 = c * c;
    if (!(c > 0.0) || c2 < 1e-8) return 0.0;
    const double a2 = alpha * alpha;
    return std::exp((c2 - 1.0) / (a2 * c2)) / (std::numbers::pi * a2 * c2 * c2);
}
// Cook and Torrance's G = min(1, 2(n.h)(n.v)/(v.h), 2(n.h)(n.l)/(v.h)) over 4 (n.l)(n.v).
double cookTorranceVisibility(const LobeGeometry& g, double) {
    const double shadowing = std::min({1.0, 2.0 * g.n_dot_h * g.n_dot_v / g.v_dot_h, 2.0 * g.n_dot_h * g.n_dot_l / g.v_dot_h});
    return shadowing / std::max(4.0 * g.n_dot_l * g.n_dot_v, kMinVisibilityDenominator);
}
constexpr MicrofacetTerms kCookTorrance{beckmannDistribution, cookTorranceVisibility, "Beckmann", "Cook-Torrance G"};
double cookTorranceLobe(const LobeGeometry& g, SpecularApprox, const Material& m) {
    return microfacetLobe(kCookTorrance, g, m);
}

// GGX (Trowbridge-Reitz): alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), 0 for n.h <= 0.
double ggxDistribution(double c, double alpha) {
    if (!(c > 0.0)) return 0.0;
    const double a2 = alpha * alpha;
    const double k = c * c * (a2 - 1.0) + 1.0;
    return a2 / (std::numbers::pi * k * k);
}
// The height-correlated Smith term over 4 (n.l)(n.v) (Heitz 2014, eq. 99, as Filament writes it).
double smithGgxVisibility(const LobeGeometry& g, double alpha) {
    const double a2 = alpha * alpha;
    const double nl = g.n_dot_l, nv = g.n_dot_v;
    const double smith = nl * std::sqrt(nv * nv * (1.0 - a2) + a2) + nv * std::sqrt(nl * nl * (1.0 - a2) + a2);
    return 0.5 / std::max(smith, kMinVisibilityDenominator);
}
constexpr MicrofacetTerms kGgx{ggxDistribution, smithGgxVisibility, "GGX", "height-correlated Smith"};
double ggxLobe(const LobeGeometry& g, SpecularApprox, const Material& m) { return microfacetLobe(kGgx, g, m); }

// A microfacet model's entry: its roughness r in place of a shininess, measured like Blinn-Phong's lobe
// against h, no energy factor (its lobe is a BRDF value already).
constexpr LightingModelInfo microfacetEntry(LightingModel id, const char* key, const char* name, const char* formula,
                                            const char* formula_ascii, const char* glsl_file,
                                            double (*lobe)(const LobeGeometry&, SpecularApprox, const Material&),
                                            const MicrofacetTerms& terms) {
    return LightingModelInfo{.id = id,
                             .key = key,
                             .name = name,
                             .shininess_symbol = "r",
                             .shininess_ascii = "roughness",
                             .parameter = &Material::roughness,
                             .parameter_field = "material.roughness",
                             .base_symbol = "n·h",
                             .formula = formula,
                             .formula_ascii = formula_ascii,
                             .vectors = "h = (l+v)/|l+v|",
                             .lobe_vector = "h",
                             .glsl_file = glsl_file,
                             .lobe_base = blinnPhongBase,
                             .reference_lobe = lobe,
                             .microfacet = &terms,
                             .energy_factor = nullptr,
                             .energy_formula = "",
                             .energy_formula_ascii = ""};
}

constexpr std::array kModels{
    LightingModelInfo{.id = LightingModel::Phong,
                      .key = "phong",
                      .name = "Phong",
                      .shininess_symbol = "α",
                      .shininess_ascii = "alpha",
                      .parameter = &Material::shininess,
                      .parameter_field = "material.shininess",
                      .base_symbol = "r·v",
                      .formula = "k_s (r·v)^α",
                      .formula_ascii = "k_s (r.v)^alpha",
                      .vectors = "r = 2(l.n)n - l",
                      .lobe_vector = "r",
                      .glsl_file = "model_phong.glsl",
                      .lobe_base = phongBase,
                      .reference_lobe = phongLobe,
                      .microfacet = nullptr,
                      .energy_factor = phongEnergy,
                      .energy_formula = "(α+2)/2π",
                      .energy_formula_ascii = "(alpha+2)/(2 pi)"},
    LightingModelInfo{.id = LightingModel::BlinnPhong,
                      .key = "blinn-phong",
                      .name = "Blinn-Phong",
                      .shininess_symbol = "β",
                      .shininess_ascii = "beta",
                      .parameter = &Material::shininess,
                      .parameter_field = "material.shininess",
                      .base_symbol = "n·h",
                      .formula = "k_s (n·h)^β",
                      .formula_ascii = "k_s (n.h)^beta",
                      .vectors = "h = (l+v)/|l+v|",
                      .lobe_vector = "h",
                      .glsl_file = "model_blinn_phong.glsl",
                      .lobe_base = blinnPhongBase,
                      .reference_lobe = blinnPhongLobe,
                      .microfacet = nullptr,
                      .energy_factor = blinnPhongEnergy,
                      .energy_formula = "(β+8)/8π",
                      .energy_formula_ascii = "(beta+8)/(8 pi)"},
    microfacetEntry(LightingModel::CookTorrance, "cook-torrance", "Cook-Torrance",
                    "F D V (n·l), D Beckmann, V = G/(4 n·l n·v)", "F D V (n.l), D Beckmann, V = G/(4 n.l n.v)",
                    "model_cook_torrance.glsl", cookTorranceLobe, kCookTorrance),
    microfacetEntry(LightingModel::Ggx, "ggx", "GGX", "F D V (n·l), D GGX, V Smith (height-correlated)",
                    "F D V (n.l), D GGX, V Smith (height-correlated)", "model_ggx.glsl", ggxLobe, kGgx),
};

constexpr bool inEnumOrder() {
    for (std::size_t i = 0; i < kModels.size(); ++i)
        if (kModels[i].id != static_cast<LightingModel>(i)) return false;
    return true;
}
static_assert(inEnumOrder(), "kModels is indexed by LightingModel");

constexpr auto kIds = [] {
    std::array<LightingModel, kModels.size()> ids{};
    for (std::size_t i = 0; i < kModels.size(); ++i) ids[i] = kModels[i].id;
    return ids;
}();

}  // namespace

std::span<const LightingModelInfo> lightingModels() { return kModels; }

std::span<const LightingModel> lightingModelIds() { return kIds; }

const LightingModelInfo& info(LightingModel model) {
    const auto index = static_cast<std::size_t>(model);
    if (index >= kModels.size())
        throw std::invalid_argument("LightingModel: no such model (" + std::to_string(index) + ")");
    return kModels[index];
}

double beckmannAlphaForBlinnPhong(double beta) { return std::sqrt(2.0 / (beta + 2.0)); }

double blinnPhongExponentForBeckmann(double alpha) { return 2.0 / (alpha * alpha) - 2.0; }

LightingModel nextModel(LightingModel model) {
    const auto index = static_cast<std::size_t>(model);
    return kModels[(index + 1) % kModels.size()].id;
}

const char* toString(LightingModel model) {
    const auto index = static_cast<std::size_t>(model);
    return index < kModels.size() ? kModels[index].key : "?";
}

bool parse(const std::string& name, LightingModel& out) {
    for (const LightingModelInfo& m : kModels) {
        if (name == m.key) {
            out = m.id;
            return true;
        }
    }
    return false;
}

}  // namespace shadelab
