// probe.cpp — the vector probe's numbers (from shadeReference) and their formula text.
//
// Every number here is read from shadeReference's result; the probe only adds the values a reader
// needs to follow the formula (the attenuation coefficients, the spot cone's cosines) and the words
// that explain a zero. Recomputing any lighting here would let the probe drift from the reference.
#include "shadelab/probe.h"

#include "shadelab/lighting_models.h"
#include "shadelab/number_format.h"
#include "shadelab/reference.h"
#include "shadelab/texture_sampler.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace shadelab {
namespace {

bool isZero(const Vec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

// Explains a light that adds nothing (or only part) at the point. The order follows the order of the
// checks in reference.cpp's evaluateLight, so the first reason given is the one that applied.
std::string explainLight(const Light& light, const ProbeLight& p, const ProbeReport& report) {
    if (!light.enabled) return "disabled";
    if (isZero(p.l)) {
        return light.type == LightType::Directional ? "its direction has no length: adds nothing"
                                                    : "the light sits on the point (d = 0), l has no direction: adds nothing";
    }
    if (!p.contributes) {
        if (light.type != LightType::Directional && !(p.attenuation > 0.0 && std::isfinite(1.0 / p.attenuation)))
            return "A(d) is not > 0 (invalid attenuation): adds nothing";
        if (light.type == LightType::Spot && !(p.spot > 0.0)) {
            if (p.spot_cos_angle < p.spot_cos_cutoff)
                return "outside the spot cone (cos γ = " + formatProbeNumber(p.spot_cos_angle) +
                       " < cos cutoff = " + formatProbeNumber(p.spot_cos_cutoff) + "): adds nothing";
            return "invalid spot parameters: adds nothing";
        }
        if (isZero(report.n)) return "no normal at the point: ambient only";
        return "its contribution is not finite (invalid values): adds nothing";
    }
    if (!(p.n_dot_l > 0.0)) return "faces away from the light (n·l ≤ 0): no diffuse, no specular";
    if (isZero(report.v)) return "the eye sits on the point: no specular";
    if (!(report.n_dot_v > 0.0)) return "seen from behind (n·v ≤ 0): no specular";
    return {};
}

std::string vec(const Vec3& v) {
    return "(" + formatProbeNumber(v.x) + ", " + formatProbeNumber(v.y) + ", " + formatProbeNumber(v.z) + ")";
}

// Shortest text for a coefficient the user typed (0.09, 0.032, 1): %g keeps 6 significant digits.
std::string coefficient(double value) { return formatShort(value); }


std::string specularLine(const ProbeReport& report, const ProbeLight& p) {
    const char* s = info(report.model).shininess_symbol;
    const std::string shininess = formatProbeNumber(report.material.shininess);
    if (!(p.n_dot_l > 0.0)) return "spec = 0 (gated: n·l ≤ 0)";
    if (isZero(report.v) || !(report.n_dot_v > 0.0)) return "spec = 0 (gated: n·v ≤ 0)";
    if (const MicrofacetTerms* terms = info(report.model).microfacet) {
        return std::string("spec = D·V·(n·l) = ") + formatProbeNumber(p.microfacet_d) + " [D, " + terms->distribution_name +
               ", r = " + formatProbeNumber(report.material.roughness) + "] · " + formatProbeNumber(p.microfacet_v) + " [V, " +
               terms->visibility_name + "] · " + formatProbeNumber(p.n_dot_l) + " = " + formatProbeNumber(p.specular_factor) +
               "; F (Schlick, F0 = k_s) = " + vec(p.fresnel);
    }
    const double x = std::clamp(p.specular_base, 0.0, 1.0);
    const std::string base = std::string("(") + info(report.model).base_symbol + ")";
    std::string line = "spec = ";
    switch (report.specular_approx) {
        case SpecularApprox::Pow:
            line += base + "^" + s + " = " + formatProbeNumber(x) + "^" + shininess;
            break;
        case SpecularApprox::Schlick:
            line += std::string("Schlick: x/(") + s + " − " + s + "·x + x), x = " + base + " = " + formatProbeNumber(x) +
                    ", " + s + " = " + shininess;
            break;
        case SpecularApprox::SphericalGaussian:
            line += std::string("exp2(") + s + "·log2(e)·(x − 1)), x = " + base + " = " + formatProbeNumber(x) + ", " +
                    s + " = " + shininess;
            break;
    }
    if (report.energy_normalized) {
        line += std::string(" · ") + info(report.model).energy_formula + " [" + formatProbeNumber(report.energy_factor) + "]";
    }
    return line + " = " + formatProbeNumber(p.specular_factor);
}

std::string spotLine(const ProbeLight& p) {
    if (p.type != LightType::Spot) return "spot = 1 (not a spot light)";
    std::string line = "spot: cos γ = " + formatProbeNumber(p.spot_cos_angle) + " (cutoff " +
                       coefficient(p.cutoff_deg) + "°: cos = " + formatProbeNumber(p.spot_cos_cutoff) + ")";
    if (p.spot_cos_angle < p.spot_cos_cutoff) return line + ", outside the cone: spot = 0";
    // The classic factor (cos γ)^e, shown so the soft edge's share can be read off; the total is the
    // reference's own spot value.
    const double classic = p.spot_exponent == 0.0 ? 1.0 : std::pow(std::max(p.spot_cos_angle, 0.0), p.spot_exponent);
    line += ", (cos γ)^e = " + formatProbeNumber(p.spot_cos_angle) + "^" + coefficient(p.spot_exponent) + " = " +
            formatProbeNumber(classic);
    if (p.soft_edge_deg > 0.0 && classic > 0.0)
        line += " · soft edge " + formatProbeNumber(p.spot / classic);
    return line + "  →  spot = " + formatProbeNumber(p.spot);
}

std::string attenuationLine(const ProbeLight& p) {
    if (p.type == LightType::Directional) return "A = 1 (directional lights do not attenuate)";
    const Attenuation& a = p.coefficients;
    const std::string d = formatProbeNumber(p.distance);
    return "d = " + d + "  A(d) = " + coefficient(a.constant) + " + " + coefficient(a.linear) + "·" + d + " + " +
           coefficient(a.quadratic) + "·" + formatProbeNumber(p.distance * p.distance) + " = " +
           formatProbeNumber(p.attenuation);
}

std::string uvText(const glm::dvec2& uv) { return "(" + formatProbeNumber(uv.x) + ", " + formatProbeNumber(uv.y) + ")"; }

std::string mapLine(const char* role, const char* symbol, const ProbeMapSample& m) {
    return std::string(role) + " \"" + m.map.path + "\": st = uv∘" + uvText(m.map.uv_scale) + " + " +
           uvText(m.map.uv_offset) + " = " + uvText(m.st) + ", " + toString(referenceFilter(m.map)) + ", " + toString(m.map.wrap) +
           "  →  " + symbol + " = " + vec(m.texel) + " (linear)";
}

// The uv, each map's texel, the material colours it scaled, and each term with and without the maps.
std::vector<std::string> textureLines(const ProbeReport& report) {
    std::vector<std::string> lines;
    if (!report.uv) return lines;
    const Material& k = report.base_material;
    const Material& t = report.material;
    lines.push_back("uv = " + uvText(*report.uv));
    if (report.diffuse_map) {
        const std::string d = vec(report.diffuse_map->texel);
        lines.push_back(mapLine("diffuse map", "D", *report.diffuse_map));
        lines.push_back("  k_a = D∘k_a = " + d + "∘" + vec(k.ambient) + " = " + vec(t.ambient));
        lines.push_back("  k_d = D∘k_d = " + d + "∘" + vec(k.diffuse) + " = " + vec(t.diffuse));
    }
    if (report.specular_map) {
        lines.push_back(mapLine("specular map", "S", *report.specular_map));
        lines.push_back("  k_s = S∘k_s = " + vec(report.specular_map->texel) + "∘" + vec(k.specular) + " = " +
                        vec(t.specular));
    }
    lines.push_back("texel's part: ambient " + vec(report.untextured_ambient) + " → " + vec(report.ambient) +
                    ", diffuse " + vec(report.untextured_diffuse) + " → " + vec(report.diffuse) + ", specular " +
                    vec(report.untextured_specular) + " → " + vec(report.specular) + " (without → with the maps)");
    return lines;
}

}  // namespace

std::string formatProbeNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
    char buffer[32];
    if (value != 0.0 && std::abs(value) < 1e-3)
        std::snprintf(buffer, sizeof buffer, "%.2e", value);
    else
        std::snprintf(buffer, sizeof buffer, "%.3f", value);
    return buffer;
}

namespace {

bool hasMaps(const Material& m) { return m.diffuse_map.has_value() || m.specular_map.has_value(); }

// One map at the point, sampled as materialAt samples it (sampleMap), so the texel shown is the one the
// reference lit with.
std::optional<ProbeMapSample> sampleAt(const std::optional<TextureMap>& map, const std::optional<MipChain>& chain,
                                       const ProbeUv& uv) {
    if (!map || !chain) return std::nullopt;
    ProbeMapSample sample;
    sample.map = *map;
    sample.st = transformUv(*map, uv.uv);
    sample.texel = Vec3(sampleMap(*map, *chain, uv.uv, uv.derivatives));
    return sample;
}

ProbeReport probeWith(const Scene& scene, const Vec3& world_position, const Vec3& world_normal, const Vec3& gpu_color,
                      std::size_t object, const ProbeUv* uv) {
    const Material& base = scene.objects.at(object).material;
    const bool textured = uv != nullptr && uv->maps != nullptr && hasMaps(base);
    const Material material = textured ? materialAt(base, *uv->maps, uv->uv, uv->derivatives) : base;
    const ShadeResult shaded = shadeReference(scene, material, world_position, world_normal, scene.camera.eye);

    ProbeReport report;
    report.object = object;
    report.object_name = scene.objects[object].name;
    report.position = world_position;
    report.eye = scene.camera.eye;
    report.n = shaded.n;
    report.v = shaded.v;
    report.n_dot_v = glm::dot(shaded.n, shaded.v);
    report.model = scene.model;
    report.shading = scene.shading;
    report.specular_approx = scene.options.specular_approx;
    report.energy_normalized = scene.options.energy_normalized;
    report.energy_factor =
        scene.options.energy_normalized ? energyNormalization(scene.model, material.shininess) : 1.0;
    report.material = material;
    report.base_material = base;
    if (textured) {
        report.uv = uv->uv;
        report.diffuse_map = sampleAt(base.diffuse_map, uv->maps->diffuse, *uv);
        report.specular_map = sampleAt(base.specular_map, uv->maps->specular, *uv);
        const ShadeResult plain = shadeReference(scene, base, world_position, world_normal, scene.camera.eye);
        report.untextured_ambient = plain.ambient;
        report.untextured_diffuse = plain.diffuse;
        report.untextured_specular = plain.specular;
    }
    report.ambient_light = scene.ambient_light;
    report.terms = scene.options.terms;
    report.convention = scene.options.convention;
    report.local_viewer = scene.options.local_viewer;
    report.global_ambient = shaded.global_ambient;
    report.ambient = shaded.ambient;
    report.diffuse = shaded.diffuse;
    report.specular = shaded.specular;
    report.reference = shaded.color;
    if (isZero(shaded.n))
        report.note = "the normal has no direction here: the point gets the ambient term only";
    else if (isZero(shaded.v))
        report.note = "the eye sits on the point: v has no direction, so no specular";
    else if (hasMaps(base) && !textured)
        report.note = "the material has texture maps, but the point has no uv: lit without them";

    report.lights.reserve(scene.lights.size());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const LightTerms& t = shaded.lights[i];
        ProbeLight p;
        p.index = i;
        p.type = light.type;
        p.enabled = light.enabled;
        p.contributes = t.contributes;
        p.l = t.l;
        p.r = t.r;
        p.h = t.h;
        p.n_dot_l = t.n_dot_l;
        p.r_dot_v = t.r_dot_v;
        p.n_dot_h = t.n_dot_h;
        p.distance = t.distance;
        p.coefficients = light.type == LightType::Directional ? Attenuation{} : light.attenuation;
        p.attenuation = t.attenuation;
        p.spot = t.spot;
        if (light.type == LightType::Spot) {
            const double axis_length = glm::length(light.direction);
            // -l is the unit ray from the light to the point; the cone is measured around the axis.
            p.spot_cos_angle = axis_length > 0.0 && !isZero(t.l) ? glm::dot(-t.l, light.direction / axis_length) : 0.0;
            p.spot_cos_cutoff = std::cos(light.cutoff_deg * std::numbers::pi / 180.0);
            p.cutoff_deg = light.cutoff_deg;
            p.spot_exponent = light.exponent;
            p.soft_edge_deg = light.soft_edge_deg;
        }
        p.specular_base = info(scene.model).lobe_base(LobeGeometry{t.n_dot_l, t.r_dot_v, t.n_dot_h, !isZero(t.h)});
        p.specular_factor = t.specular_factor;
        if (const MicrofacetTerms* terms = info(scene.model).microfacet; terms && t.specular_factor > 0.0) {
            const double alpha = material.roughness * material.roughness;
            const LobeGeometry g{t.n_dot_l, t.r_dot_v, t.n_dot_h, !isZero(t.h), t.n_dot_v, t.v_dot_h};
            p.microfacet_d = terms->distribution(t.n_dot_h, alpha);
            p.microfacet_v = terms->visibility(g, alpha);
            p.fresnel = t.specular_weight;
        }
        p.intensity = light.color;
        p.arriving = t.contributes ? light.color * (t.spot / t.attenuation) : Vec3{0.0};
        p.diffuse = t.diffuse;
        p.specular = t.specular;
        p.ambient = t.ambient;
        p.light_ambient = light.ambient;
        p.sum = t.diffuse + t.specular;
        p.note = explainLight(light, p, report);
        report.lights.push_back(p);
    }

    report.gpu = gpu_color;
    report.difference = glm::abs(gpu_color - report.reference);
    report.max_difference = std::max({report.difference.x, report.difference.y, report.difference.z});
    return report;
}

}  // namespace

ProbeReport probeAt(const Scene& scene, const Vec3& world_position, const Vec3& world_normal, const Vec3& gpu_color,
                    std::size_t object) {
    return probeWith(scene, world_position, world_normal, gpu_color, object, nullptr);
}

ProbeReport probeAt(const Scene& scene, const Vec3& world_position, const Vec3& world_normal, const Vec3& gpu_color,
                    std::size_t object, const ProbeUv& uv) {
    return probeWith(scene, world_position, world_normal, gpu_color, object, &uv);
}

std::string formatProbe(const ProbeReport& report) {
    const LightingModelInfo& model = info(report.model);
    std::string text;
    auto line = [&text](const std::string& l) { text += l + "\n"; };

    line("object " + std::to_string(report.object) +
         (report.object_name.empty() ? std::string() : " \"" + report.object_name + "\""));
    line("p = " + vec(report.position) + "  n = " + vec(report.n) + "  v = " + vec(report.v) +
         "  n·v = " + formatProbeNumber(report.n_dot_v));
    line(std::string(model.name) + ": " + model.formula + ", " + model.shininess_symbol + " = " + formatProbeNumber(report.material.*model.parameter) + "; " + toString(report.shading) + " shading");
    if (!report.note.empty()) line("note: " + report.note);
    for (const std::string& l : textureLines(report)) line(l);
    const bool per_light_ambient = report.convention == Convention::OpenGL;
    if (per_light_ambient)
        line(std::string("convention: classic OpenGL (per-light ambient, spec gated by n·l only, ") +
             (report.local_viewer ? "local viewer)" : "infinite viewer: v is the constant direction to the eye)"));
    else if (report.convention == Convention::LearnOpenGL)
        line("convention: LearnOpenGL (no gate on the specular lobe, linear inner/outer spot ramp)");
    if (!report.terms.ambient)
        line("ambient = off");
    else if (per_light_ambient)
        line("ambient = I_a∘k_a + Σ k_a∘a_i/A·spot = " + vec(report.ambient_light) + "∘" + vec(report.material.ambient) +
             " + " + vec(report.ambient - report.global_ambient) + " = " + vec(report.ambient));
    else
        line("ambient = I_a∘k_a = " + vec(report.ambient_light) + "∘" + vec(report.material.ambient) + " = " +
             vec(report.ambient));

    for (const ProbeLight& p : report.lights) {
        // Numbered from 1, as the lights panel and the viewport's labels number them.
        line("light " + std::to_string(p.index + 1) + " (" + toString(p.type) + ")" + (p.note.empty() ? "" : ": " + p.note));
        if (!p.enabled) continue;
        if (per_light_ambient && report.terms.ambient)
            line("  ambient  = k_a∘a_i/A·spot = " + vec(report.material.ambient) + "∘" + vec(p.light_ambient) + " / " +
                 formatProbeNumber(p.attenuation) + " · " + formatProbeNumber(p.spot) + " = " + vec(p.ambient));
        line("  " + attenuationLine(p));
        // A spot light outside its cone still gets its spot line: "outside the cone" needs its numbers.
        if (p.type == LightType::Spot && !isZero(p.l)) line("  " + spotLine(p));
        // The reference computes the dot products only for a light that reaches the point.
        if (!p.contributes) continue;
        line("  n·l = " + formatProbeNumber(p.n_dot_l) + "  r·v = " + formatProbeNumber(p.r_dot_v) +
             "  n·h = " + formatProbeNumber(p.n_dot_h));
        if (p.type != LightType::Spot) line("  " + spotLine(p));
        line("  " + specularLine(report, p));
        line("  I/A·spot = " + vec(p.intensity) + " / " + formatProbeNumber(p.attenuation) + " · " +
             formatProbeNumber(p.spot) + " = " + vec(p.arriving));
        line(report.terms.diffuse ? "  diffuse  = I/A·spot·k_d·max(n·l, 0) = " + vec(p.diffuse) : "  diffuse  = off");
        const char* weight = info(report.model).microfacet ? "F" : "k_s";
        line(report.terms.specular ? std::string("  specular = I/A·spot·") + weight + "·spec = " + vec(p.specular)
                                   : "  specular = off");
    }
    line("sum = ambient + Σ (diffuse + specular) = " + vec(report.ambient) + " + " + vec(report.diffuse) + " + " +
         vec(report.specular) + " = " + vec(report.reference));
    line("GPU = " + vec(report.gpu) + "  |GPU − reference| = " + vec(report.difference) + "  max " +
         formatProbeNumber(report.max_difference));
    if (report.shading != ShadingModel::Phong)
        line(std::string("(") + toString(report.shading) +
             " shading: the GPU lit the vertices or the polygon, the reference lights this point, so they differ "
             "by the interpolation)");
    return text;
}

}  // namespace shadelab
