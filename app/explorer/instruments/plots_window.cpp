#include "plots_window.h"

#include "widgets.h"

#include "plot_canvas.h"

#include "shadelab/lighting_models.h"
#include "shadelab/lobe.h"
#include "shadelab/reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace shadelab::instruments {

namespace {

constexpr int kLobeSamples = 361;
constexpr int kPolarSamples = 361;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::string format(const char* fmt, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, value);
    return buffer;
}

// A round grid step (1, 2 or 5 times a power of ten) giving about `divisions` lines over `span`.
double niceStep(double span, double divisions) {
    const double raw = span / divisions;
    if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double mantissa = raw / power;
    return power * (mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0);
}

ImU32 withAlpha(ImU32 colour, int alpha) {
    return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

ImVec2 plotSize(float aspect) {
    const float width = std::max(200.0f, ImGui::GetContentRegionAvail().x);
    return ImVec2(width, std::max(120.0f, width / aspect));
}

// ---- lobe ----------------------------------------------------------------------------------------

// The material of the object the plots read (PlotsState::object).
const Material& plottedMaterial(const Scene& scene, const PlotsState& state) {
    return scene.objects[std::min(state.object, scene.objects.size() - 1)].material;
}

void lobeTab(const Scene& scene, PlotsState& state) {
    const double s = plottedMaterial(scene, state).shininess;
    const bool phong_scene = scene.model == LightingModel::Phong;
    ImGui::TextWrapped("The specular lobe against θ_r, the angle between v and the mirror direction r. Blinn-Phong's "
                       "(n·h)^β is plotted in the plane of incidence, where θ_h = θ_r/2: that halving is why the same "
                       "exponent gives a wider Blinn-Phong highlight, and why β ≈ 4α matches Phong.");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
    float max_angle = static_cast<float>(state.lobe_max_angle_deg);
    if (ImGui::SliderFloat("θ_r range (°)", &max_angle, 5.0f, 90.0f, "%.0f")) state.lobe_max_angle_deg = max_angle;
    ImGui::SameLine();
    ImGui::Checkbox(phong_scene ? "Blinn-Phong with β = 4α" : "Phong with α = β/4", &state.show_matched);

    const double matched = phong_scene ? blinnExponentFromPhong(s) : phongExponentFromBlinn(s);
    const auto same = sampleLobes(s, s, kLobeSamples, state.lobe_max_angle_deg, scene.options);
    const auto converted = phong_scene ? sampleLobes(s, matched, kLobeSamples, state.lobe_max_angle_deg, scene.options)
                                       : sampleLobes(matched, s, kLobeSamples, state.lobe_max_angle_deg, scene.options);
    std::vector<double> xs, phong, blinn, other;
    double y_max = 1.0;
    for (std::size_t i = 0; i < same.size(); ++i) {
        xs.push_back(same[i].angle_deg);
        phong.push_back(same[i].phong);
        blinn.push_back(same[i].blinn);
        other.push_back(phong_scene ? converted[i].blinn : converted[i].phong);
        y_max = std::max({y_max, same[i].phong, same[i].blinn, state.show_matched ? other.back() : 0.0});
    }
    const PlotCanvas canvas("lobe", plotSize(1.8f), 0.0, state.lobe_max_angle_deg, 0.0, y_max * 1.05);
    canvas.gridX(state.lobe_max_angle_deg > 30.0 ? 15.0 : 5.0, "%.0f°");
    canvas.gridY(niceStep(y_max, 4.0), "%.2f");
    // The scene's own model is drawn wide underneath, so the converted curve drawn thin on top of
    // it stays visible where the two nearly coincide (which is the point of β = 4α).
    canvas.curve(xs, phong, phongColour(), phong_scene ? 5.0f : 2.0f);
    canvas.curve(xs, blinn, blinnColour(), phong_scene ? 2.0f : 5.0f);
    if (state.show_matched) canvas.curve(xs, other, matchedColour(), 1.5f);
    // Cook-Torrance's Beckmann distribution at Walter et al.'s alpha = sqrt(2/(β+2)) for β = s, as a
    // fraction of its peak: it hugs the Blinn-Phong lobe near the peak, which is what ties the two.
    const ImU32 beckmann_colour = IM_COL32(200, 130, 255, 255);
    std::vector<double> beckmann;
    for (double x : xs) beckmann.push_back(beckmannLobe(x, s));
    canvas.curve(xs, beckmann, beckmann_colour, 1.5f);
    std::vector<std::pair<ImU32, std::string>> legend{
        {phongColour(), "Phong (r·v)^α, α = " + format("%g", s)},
        {blinnColour(), "Blinn-Phong (n·h)^β, β = " + format("%g", s)},
        {beckmann_colour, "Beckmann D / D(0), α = √(2/(β+2)) = " + format("%.3g", beckmannAlphaForBlinnPhong(s))}};
    if (state.show_matched)
        legend.push_back({matchedColour(), phong_scene ? "Blinn-Phong, β = 4α = " + format("%g", matched)
                                                       : "Phong, α = β/4 = " + format("%g", matched)});
    canvas.legend(legend);
    if (canvas.hovered()) {
        const double angle = std::clamp(canvas.mouseX(), 0.0, state.lobe_max_angle_deg);
        canvas.line(angle, 0.0, angle, y_max * 1.05, IM_COL32(255, 255, 255, 90));
        ImGui::SetTooltip("θ_r = %.1f°\nPhong: %.4f\nBlinn-Phong (β = %g): %.4f\n%s %.4f", angle,
                          phongLobe(angle, s, scene.options), s, blinnLobe(angle, s, scene.options),
                          phong_scene ? "Blinn-Phong, β = 4α:" : "Phong, α = β/4:",
                          phong_scene ? blinnLobe(angle, matched, scene.options) : phongLobe(angle, matched, scene.options));
    }
    ImGui::TextDisabled("The scene uses %s; x axis θ_r in degrees, y axis the lobe%s.",
                        phong_scene ? "Phong (bold)" : "Blinn-Phong (bold)",
                        scene.options.energy_normalized ? " times its energy normalisation" : "");
}

// ---- polar ---------------------------------------------------------------------------------------

void polarTab(const Scene& scene, PlotsState& state) {
    ImGui::TextWrapped("Reflected intensity in the plane of incidence for one white light of intensity 1, as BRDF "
                       "Explorer draws it: the distance from the centre along each outgoing direction is "
                       "k_d·max(n·l, 0) + k_s·spec. The diffuse part is a half circle; the lobe points along the mirror "
                       "direction.");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
    float incident = static_cast<float>(state.incident_deg);
    if (ImGui::SliderFloat("angle of incidence θ_i (°)", &incident, 0.0f, 89.0f, "%.0f")) state.incident_deg = incident;

    // The plotted object's material alone (samplePlaneOfIncidence reads the first object's).
    Scene plotted = scene;
    plotted.objects = {scene.objects[std::min(state.object, scene.objects.size() - 1)]};
    const auto samples = samplePlaneOfIncidence(plotted, state.incident_deg, kPolarSamples);
    double radius = 1e-6;
    for (const PolarSample& p : samples) radius = std::max({radius, p.total.x, p.total.y, p.total.z});
    radius *= 1.1;
    const PlotCanvas canvas("polar", plotSize(2.0f), -radius, radius, 0.0, radius);
    ImDrawList* list = canvas.drawList();
    // Rings at round fractions of the scale, the normal, the incoming light and the mirror direction.
    const double ring = niceStep(radius, 4.0);
    const ImVec2 centre = canvas.toScreen(0.0, 0.0);
    const float pixels_per_unit = (canvas.max().x - canvas.min().x) / static_cast<float>(2.0 * radius);
    list->PushClipRect(canvas.min(), canvas.max(), true);
    for (double r = ring; r < radius; r += ring) {
        list->PathArcTo(centre, static_cast<float>(r) * pixels_per_unit, static_cast<float>(std::numbers::pi), 2.0f * static_cast<float>(std::numbers::pi), 64);
        list->PathStroke(gridColour(), ImDrawFlags_None, 1.0f);
        const ImVec2 at = canvas.toScreen(r, 0.0);  // label just above the baseline, inside the frame
        list->AddText(ImVec2(at.x + 2.0f, at.y - ImGui::GetFontSize() - 1.0f), axisTextColour(), format("%g", r).c_str());
    }
    list->PopClipRect();
    const double ti = radians(state.incident_deg);
    canvas.line(0.0, 0.0, 0.0, radius, IM_COL32(255, 255, 255, 120));
    canvas.text(0.0, radius * 0.95, axisTextColour(), "n");
    canvas.line(0.0, 0.0, -std::sin(ti) * radius, std::cos(ti) * radius, IM_COL32(255, 230, 120, 255), 2.0f);
    canvas.text(-std::sin(ti) * radius * 0.9, std::cos(ti) * radius * 0.9, IM_COL32(255, 230, 120, 255), "l");
    canvas.line(0.0, 0.0, std::sin(ti) * radius, std::cos(ti) * radius, IM_COL32(255, 230, 120, 90), 1.0f);
    canvas.text(std::sin(ti) * radius * 0.9, std::cos(ti) * radius * 0.9, IM_COL32(255, 230, 120, 160), "r");

    const ImU32 channel_colours[3] = {IM_COL32(255, 90, 90, 255), IM_COL32(90, 255, 90, 255), IM_COL32(100, 140, 255, 255)};
    for (int c = 0; c < 3; ++c) {
        std::vector<double> xs, ys, dx, dy;
        for (const PolarSample& p : samples) {
            const double to = radians(p.outgoing_deg);
            xs.push_back(p.total[c] * std::sin(to));
            ys.push_back(p.total[c] * std::cos(to));
            dx.push_back(p.diffuse[c] * std::sin(to));
            dy.push_back(p.diffuse[c] * std::cos(to));
        }
        canvas.curve(dx, dy, withAlpha(channel_colours[c], 80), 1.0f);
        canvas.curve(xs, ys, channel_colours[c], 2.0f);
    }
    canvas.legend({{channel_colours[0], "R"}, {channel_colours[1], "G"}, {channel_colours[2], "B"},
                   {IM_COL32(200, 200, 200, 80), "diffuse only"}});
    if (canvas.hovered()) {
        const double angle = std::atan2(canvas.mouseX(), canvas.mouseY()) * 180.0 / std::numbers::pi;
        const auto& p = samples[static_cast<std::size_t>(std::clamp((angle + 90.0) / 180.0 * (kPolarSamples - 1), 0.0,
                                                                    kPolarSamples - 1.0) + 0.5)];
        ImGui::SetTooltip("outgoing %.1f° (mirror at %.1f°)\ntotal (%.4f, %.4f, %.4f)\ndiffuse (%.4f, %.4f, %.4f)",
                          p.outgoing_deg, state.incident_deg, p.total.x, p.total.y, p.total.z, p.diffuse.x, p.diffuse.y,
                          p.diffuse.z);
    }
}

// ---- alpha <-> beta ------------------------------------------------------------------------------

bool converterTab(Scene& scene, PlotsState& state) {
    bool changed = false;
    const double min_exponent = 0.1, max_exponent = 4096.0;
    if (state.converter_from_scene) {
        const double shininess = plottedMaterial(scene, state).shininess;
        const double from_scene = scene.model == LightingModel::Phong ? shininess : phongExponentFromBlinn(shininess);
        if (from_scene >= min_exponent && from_scene <= max_exponent) {
            state.converter_alpha = from_scene;
            state.converter_problem.clear();
        } else {
            state.converter_problem = "the scene's α = " + format("%g", from_scene) + " is outside [0.1, 4096]";
        }
        state.converter_from_scene = false;
    }
    ImGui::TextWrapped("β ≈ 4α: near the mirror direction cos^α θ ≈ 1 − αθ²/2 and cos^β(θ/2) ≈ 1 − βθ²/8. The "
                       "least-squares β over 0–90° is a little more than 4α for small α and tends to 4α as α grows.");
    // The drags keep to a sensible range; a value typed outside it (Ctrl+click) is refused with a
    // message rather than clamped.
    const double min_beta = 4.0 * min_exponent, max_beta = 4.0 * max_exponent;
    double alpha = state.converter_alpha;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    const bool alpha_edited =
        ImGui::DragScalar("Phong α", ImGuiDataType_Double, &alpha, 0.25f, &min_exponent, &max_exponent, "%.2f");
    double beta = blinnExponentFromPhong(state.converter_alpha);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    const bool beta_edited =
        ImGui::DragScalar("Blinn-Phong β = 4α", ImGuiDataType_Double, &beta, 1.0f, &min_beta, &max_beta, "%.2f");
    if (alpha_edited) {
        if (std::isfinite(alpha) && alpha >= min_exponent && alpha <= max_exponent) {
            state.converter_alpha = alpha;
            state.converter_problem.clear();
        } else {
            state.converter_problem = "α must be in [0.1, 4096], got " + format("%g", alpha);
        }
    }
    if (beta_edited) {
        if (std::isfinite(beta) && beta >= min_beta && beta <= max_beta) {
            state.converter_alpha = phongExponentFromBlinn(beta);
            state.converter_problem.clear();
        } else {
            state.converter_problem = "β must be in [0.4, 16384], got " + format("%g", beta);
        }
    }
    if (!state.converter_problem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.72f, 0.25f, 1.0f), "Not applied: %s",
                                                             state.converter_problem.c_str());
    if (state.fitted_for_alpha != state.converter_alpha) {
        state.fitted_beta = fitBlinnExponent(state.converter_alpha);
        state.fitted_for_alpha = state.converter_alpha;
    }
    const double a = state.converter_alpha;
    ImGui::Text("least-squares β = %.3f  (= %.3f α)   mismatch: 4α %.2e, fit %.2e", state.fitted_beta,
                state.fitted_beta / a, lobeMismatch(a, 4.0 * a), lobeMismatch(a, state.fitted_beta));

    const auto four = sampleLobes(a, 4.0 * a, kLobeSamples, 90.0);
    const auto fit = sampleLobes(a, state.fitted_beta, kLobeSamples, 90.0);
    std::vector<double> xs, phong, blinn4, blinnfit;
    for (std::size_t i = 0; i < four.size(); ++i) {
        xs.push_back(four[i].angle_deg);
        phong.push_back(four[i].phong);
        blinn4.push_back(four[i].blinn);
        blinnfit.push_back(fit[i].blinn);
    }
    const PlotCanvas canvas("converter", plotSize(2.2f), 0.0, 90.0, 0.0, 1.05);
    canvas.gridX(15.0, "%.0f°");
    canvas.gridY(0.25, "%.2f");
    canvas.curve(xs, phong, phongColour(), 5.0f);
    canvas.curve(xs, blinn4, blinnColour(), 2.0f);
    canvas.curve(xs, blinnfit, matchedColour(), 1.5f);
    canvas.legend({{phongColour(), "Phong α = " + format("%g", a)},
                   {blinnColour(), "Blinn-Phong β = 4α = " + format("%g", 4.0 * a)},
                   {matchedColour(), "Blinn-Phong β = " + format("%.2f", state.fitted_beta) + " (fit)"}});

    if (ImGui::Button("Use α from the scene")) state.converter_from_scene = true;
    ImGui::SameLine();
    if (scene.model == LightingModel::Phong) {
        if (ImGui::Button("Switch the scene to Blinn-Phong, β = 4α")) {
            scene.model = LightingModel::BlinnPhong;
            // The model is the scene's: every object's exponent is converted, not only the plotted one.
            for (Object& object : scene.objects) object.material.shininess = blinnExponentFromPhong(object.material.shininess);
            changed = true;
        }
    } else if (ImGui::Button("Switch the scene to Phong, α = β/4")) {
        scene.model = LightingModel::Phong;
        for (Object& object : scene.objects) object.material.shininess = phongExponentFromBlinn(object.material.shininess);
        changed = true;
    }
    if (changed) state.converter_from_scene = true;
    return changed;
}

// ---- attenuation table ---------------------------------------------------------------------------

bool attenuationTab(Scene& scene, int selected_light, PlotsState& state) {
    bool changed = false;
    const bool valid_index = selected_light >= 0 && static_cast<std::size_t>(selected_light) < scene.lights.size();
    Light* light = valid_index ? &scene.lights[static_cast<std::size_t>(selected_light)] : nullptr;
    const bool attenuates = light != nullptr && light->type != LightType::Directional;
    if (!valid_index)
        ImGui::TextWrapped("No light is selected: add or select a light in the panel to apply a row.");
    else if (!attenuates)
        ImGui::TextWrapped("Light %d is directional: directional lights do not attenuate. Select a point or spot light.",
                           selected_light + 1);  // numbered from 1, as in the lights panel
    else
        ImGui::Text("Applies to light %d (%s), now A(d) = %g + %g·d + %g·d²", selected_light + 1, toString(light->type),
                    light->attenuation.constant, light->attenuation.linear, light->attenuation.quadratic);
    ImGui::TextWrapped("The usual triples (LearnOpenGL, Ogre3D) for a light that should reach a given range; at d = "
                       "range about 1%% of the light is left. \"1%% at\" is where 1/A(d) = 0.01 exactly.");

    // The row the light uses now, or table.size() for none (an index, not an optional, keeps GCC's
    // -Wmaybe-uninitialized quiet in the comparisons below).
    const auto table = attenuationRangeTable();
    std::size_t current = table.size();
    if (attenuates)
        if (const auto found = findAttenuationRange(light->attenuation)) current = *found;
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
    if (ImGui::BeginTable("ranges", 6, flags)) {
        for (const char* heading : {"range", "constant", "linear", "quadratic", "1% at", ""}) ImGui::TableSetupColumn(heading);
        ImGui::TableHeadersRow();
        for (std::size_t i = 0; i < table.size(); ++i) {
            const AttenuationRange& row = table[i];
            ImGui::TableNextRow();
            if (current == i) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(80, 120, 60, 160));
            ImGui::TableNextColumn();
            ImGui::Text("%g", row.range);
            ImGui::TableNextColumn();
            ImGui::Text("%g", row.attenuation.constant);
            ImGui::TableNextColumn();
            ImGui::Text("%g", row.attenuation.linear);
            ImGui::TableNextColumn();
            ImGui::Text("%g", row.attenuation.quadratic);
            ImGui::TableNextColumn();
            ImGui::Text("%.1f", distanceForFraction(row.attenuation, 0.01));
            ImGui::TableNextColumn();
            ImGui::PushID(static_cast<int>(i));
            if (!attenuates) ImGui::BeginDisabled();
            if (ImGui::SmallButton(current == i ? "in use" : "Use") && attenuates && current != i) {
                light->attenuation = row.attenuation;
                changed = true;
            }
            const ImVec2 button_min = ImGui::GetItemRectMin(), button_max = ImGui::GetItemRectMax();
            if (state.use_buttons.size() <= i) state.use_buttons.resize(i + 1);
            state.use_buttons[i] = {button_min.x, button_min.y, button_max.x - button_min.x, button_max.y - button_min.y};
            if (!attenuates) ImGui::EndDisabled();
            ImGui::PopID();
        }
        ImGui::EndTable();
    }

    if (attenuates) {
        // 1/A(d) of the light as it is now: the panel's curve (widgets.h), the object's distance marked.
        // The widgets are sized for the explorer's 15-pixel font.
        app::attenuationCurve(*light, scene, ImGui::GetFontSize() / 15.0f, state.object);
    }
    return changed;
}

}  // namespace

bool drawPlotsWindow(Scene& scene, int selected_light, PlotsState& state, bool* open) {
    if (open != nullptr && !*open) return false;
    ImGui::SetNextWindowSize(ImVec2(620, 520), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Plots", open)) {
        ImGui::End();
        return false;
    }
    bool changed = false;
    // The plot functions refuse an invalid shininess; the panel never sets one, but a scene from
    // elsewhere might, and the window should say so rather than throw through the frame.
    const double shininess = scene.objects.empty() ? 0.0 : plottedMaterial(scene, state).shininess;
    if (scene.objects.empty() || !std::isfinite(shininess) || shininess < 0.0) {
        ImGui::TextWrapped("The material's shininess (%g) is not a finite number >= 0: nothing to plot.", shininess);
    } else if (ImGui::BeginTabBar("plots")) {
        auto flags = [&state](int tab) {
            return state.select_tab == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
        };
        if (ImGui::BeginTabItem("Lobe", nullptr, flags(0))) {
            lobeTab(scene, state);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Polar", nullptr, flags(1))) {
            polarTab(scene, state);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("α ↔ β", nullptr, flags(2))) {
            changed |= converterTab(scene, state);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Attenuation", nullptr, flags(3))) {
            changed |= attenuationTab(scene, selected_light, state);
            ImGui::EndTabItem();
        }
        state.select_tab = -1;
        ImGui::EndTabBar();
    }
    ImGui::End();
    return changed;
}

}  // namespace shadelab::instruments

namespace shadelab::app {

bool PlotsInstrument::runCommand(Command command) {
    if (command != Command::TogglePlots) return false;
    open_ = !open_;
    return true;
}

void PlotsInstrument::drawOpenWindow(InstrumentFrame& frame) {
    state_.object = split_.overrideTarget().object;  // the explorer's selection
    instruments::drawPlotsWindow(frame.scene, frame.selected_light, state_, &open_);
}

}  // namespace shadelab::app
