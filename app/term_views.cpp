#include "term_views.h"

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

}  // namespace shadelab::app
