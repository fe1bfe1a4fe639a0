#include "term_views.h"

#include <string>

namespace shadelab::app {

Terms termsFor(TermView view) {
    switch (view) {
    case TermView::AmbientOnly: return Terms{.ambient = true, .diffuse = false, .specular = false};
    case TermView::DiffuseOnly: return Terms{.ambient = false, .diffuse = true, .specular = false};
    case TermView::SpecularOnly: return Terms{.ambient = false, .diffuse = false, .specular = true};
    case TermView::Sum: return Terms{.ambient = true, .diffuse = true, .specular = true};
    }
    return Terms{};
}

std::optional<TermView> termViewOf(const Terms& terms) {
    for (TermView view : kTermViews) {
        if (termsFor(view) == terms) return view;
    }
    return std::nullopt;
}

const char* label(TermView view) {
    switch (view) {
    case TermView::AmbientOnly: return "ambient only";
    case TermView::DiffuseOnly: return "diffuse only";
    case TermView::SpecularOnly: return "specular only";
    case TermView::Sum: return "sum";
    }
    return "?";
}

const char* formula(TermView view) {
    switch (view) {
    case TermView::AmbientOnly: return "I_a k_a";
    case TermView::DiffuseOnly: return "Σ (I_p / A(d)) · spot · k_d max(n·l, 0)";
    case TermView::SpecularOnly: return "Σ (I_p / A(d)) · spot · k_s spec";
    case TermView::Sum: return "I_a k_a + Σ (I_p / A(d)) · spot · (k_d max(n·l, 0) + k_s spec)";
    }
    return "?";
}

// ---- false-colour views --------------------------------------------------------------------------

const char* falseColorKey(FalseColorView view) {
    switch (view) {
    case FalseColorView::NDotL: return "8";
    case FalseColorView::Attenuation: return "9";
    case FalseColorView::Spot: return "0";
    case FalseColorView::Normal: return "-";
    case FalseColorView::Uv:
    case FalseColorView::Texture:
    case FalseColorView::Distribution:
    case FalseColorView::Fresnel: return "";  // menu and window only
    }
    return "";
}

const char* falseColorDescription(FalseColorView view) {
    switch (view) {
    case FalseColorView::NDotL: return "n·l of one light: -1 .. 0 (blue, the unlit side) .. 1";
    case FalseColorView::Attenuation: return "1/A(d) of one point or spot light: 0 .. the largest in the pane";
    case FalseColorView::Spot: return "the spot factor of one spot light: 0 .. 1, under the scene's convention";
    case FalseColorView::Normal: return "the unit normal as colour n·0.5 + 0.5: x→R y→G z→B";
    case FalseColorView::Uv:
        return "the mesh uv as colour (fract u, fract v, 0): u→R v→G; objects without maps are grey";
    case FalseColorView::Texture:
        return "the diffuse map's texel alone, unlit (sRGB as in the file); objects without one are grey";
    case FalseColorView::Distribution:
        return "the microfacet distribution D(n·h) of one light: 0 .. the largest in the pane, per sr; Phong "
               "and Blinn-Phong have none";
    case FalseColorView::Fresnel:
        return "Schlick's F of one light, the mean of R, G, B: 0 .. 1, F0 = k_s; Phong and Blinn-Phong have none";
    }
    return "";
}

namespace {

bool suits(const Light& light, FalseColorView view) {
    switch (view) {
    case FalseColorView::Attenuation: return light.type != LightType::Directional;
    case FalseColorView::Spot: return light.type == LightType::Spot;
    case FalseColorView::NDotL:
    case FalseColorView::Normal:
    case FalseColorView::Uv:
    case FalseColorView::Texture:
    case FalseColorView::Distribution:
    case FalseColorView::Fresnel: return true;
    }
    return true;
}

}  // namespace

int preferredLight(const Scene& scene, FalseColorView view, int current) {
    const int count = static_cast<int>(scene.lights.size());
    if (count == 0) return 0;
    if (current < 0 || current >= count) current = 0;
    if (suits(scene.lights[static_cast<std::size_t>(current)], view)) return current;
    for (int i = 0; i < count; ++i)
        if (suits(scene.lights[static_cast<std::size_t>(i)], view)) return i;
    return current;
}

std::string lightChoiceLabel(const Scene& scene, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= scene.lights.size()) return "light " + std::to_string(index + 1) + " (none)";
    const Light& light = scene.lights[static_cast<std::size_t>(index)];
    return "light " + std::to_string(index + 1) + " (" + toString(light.type) + (light.enabled ? ")" : ", off)");
}

}  // namespace shadelab::app
