#include "panel.h"

#include "objects_section.h"
#include "scene_objects.h"
#include "shadelab/image_size.h"
#include "shadelab/validity.h"
#include "slider_mappings.h"
#include "texture_slots.h"
#include "term_views.h"
#include "widgets.h"

#include "shadelab/gl_interface.h"
#include "shadelab/lighting_models.h"
#include "shadelab/materials.h"
#include "shadelab/mesh.h"
#include "shadelab/number_format.h"
#include "shadelab/preset.h"
#include "shadelab/reference.h"

#include <imgui_stdlib.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace shadelab::app {

namespace fs = std::filesystem;

void PanelState::resetFor(const Scene& scene) {
    selected_object = 0;
    link_ambient_to_diffuse = scene.objects[0].material.ambient == scene.objects[0].material.diffuse;
    selected_light = 0;
    mesh_error.clear();
    refused.clear();
    obj_path_input = scene.objects[0].mesh.shape == MeshShape::Obj ? scene.objects[0].mesh.obj_path : std::string();
}

void PanelRequests::merge(const PanelRequests& other) {
    if (other.open_preset) open_preset = other.open_preset;
    show_open_dialog |= other.show_open_dialog;
    save |= other.save;
    show_save_as_dialog |= other.show_save_as_dialog;
    new_default_scene |= other.new_default_scene;
    screenshot |= other.screenshot;
    copy_link |= other.copy_link;
    reset_camera |= other.reset_camera;
    frame_selection |= other.frame_selection;
    frame_scene |= other.frame_scene;
}

namespace {

// "lights[N].name" for the selected light, as --animate names it.
std::string lightField(const PanelState& state, const char* name) {
    return "lights[" + std::to_string(state.selected_light) + "]." + name;
}


// ---- sections ------------------------------------------------------------------------------------

std::string displayName(const fs::path& p) { return p.filename().string(); }

void presetSection(Scene& scene, const PanelEnvironment& env, PanelRequests& requests) {
    ImGui::InputText("Name", &scene.name);
    ImGui::TextDisabled("File:");
    ImGui::SameLine();
    ImGui::TextUnformatted(env.document_label.c_str());
    if (env.modified) {
        ImGui::SameLine();
        ImGui::TextColored(modifiedColour(), "(modified)");
    }
    if (ImGui::Button("Open...")) requests.show_open_dialog = true;
    ImGui::SameLine();
    if (ImGui::Button("Save")) requests.save = true;
    ImGui::SameLine();
    if (ImGui::Button("Save as...")) requests.show_save_as_dialog = true;
    ImGui::SameLine();
    if (ImGui::Button("Default scene")) requests.new_default_scene = true;

    if (ImGui::BeginCombo("Examples", env.example_presets.empty() ? "(none found)" : "choose...")) {
        for (const ListedPreset& p : env.example_presets) {
            if (ImGui::Selectable(p.label.c_str())) requests.open_preset = p.path;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.path.string().c_str());
        }
        ImGui::EndCombo();
    }
    if (ImGui::BeginCombo("Recent", env.recent_presets.empty() ? "(none yet)" : "choose...")) {
        for (const fs::path& p : env.recent_presets) {
            if (ImGui::Selectable(p.string().c_str())) requests.open_preset = p;
        }
        ImGui::EndCombo();
    }
}

void shadingSection(Scene& scene, PanelState& state) {
    ImGui::TextUnformatted("Shading");
    helpMarker("Flat: one normal and one colour per polygon. Gouraud: lit per vertex, colours interpolated. "
               "Phong: normals interpolated, lit per pixel. Keys 1 / 2 / 3.");
    const std::array<std::pair<ShadingModel, const char*>, 3> shadings{
        {{ShadingModel::Flat, "Flat (1)"}, {ShadingModel::Gouraud, "Gouraud (2)"}, {ShadingModel::Phong, "Phong (3)"}}};
    const std::array<const char*, 3> shading_names{"shading.flat", "shading.gouraud", "shading.phong"};
    for (std::size_t i = 0; i < shadings.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(shadings[i].second, scene.shading == shadings[i].first)) scene.shading = shadings[i].first;
        recordRect(state, shading_names[i]);
    }
    ImGui::TextUnformatted("Lighting model (B: next)");
    std::string model_help;
    for (const LightingModelInfo& m : lightingModels())
        model_help += std::string(m.name) + ": " + m.formula_ascii + " with " + m.vectors + ". ";
    helpMarker((model_help + "Key B steps to the next model.").c_str());
    for (const LightingModelInfo& m : lightingModels()) {
        if (m.id != lightingModels().front().id) ImGui::SameLine();
        if (ImGui::RadioButton(m.name, scene.model == m.id)) scene.model = m.id;
        recordRect(state, (std::string("model.") + m.key).c_str());
    }

    ImGui::Checkbox("Energy-normalised specular (E)", &scene.options.energy_normalized);
    std::string energy_help = "Multiplies the lobe by";
    for (const LightingModelInfo& m : lightingModels())
        if (m.energy_factor) energy_help += std::string(" ") + m.energy_formula_ascii + " for " + m.name + ",";
    helpMarker((energy_help + " so a sharper highlight is also brighter and the reflected energy stays about the same.").c_str());
    ImGui::TextUnformatted("Terms");
    ImGui::SameLine();
    ImGui::Checkbox("ambient", &scene.options.terms.ambient);
    ImGui::SameLine();
    ImGui::Checkbox("diffuse", &scene.options.terms.diffuse);
    ImGui::SameLine();
    ImGui::Checkbox("specular", &scene.options.terms.specular);
    // One click each: a single term alone, or the sum (keys 4-7).
    ImGui::TextUnformatted("View");
    const std::optional<TermView> shown = termViewOf(scene.options.terms);
    const std::array<const char*, 4> term_buttons{"ambient (4)", "diffuse (5)", "specular (6)", "sum (7)"};
    const std::array<const char*, 4> term_names{"terms.ambient", "terms.diffuse", "terms.specular", "terms.sum"};
    for (std::size_t i = 0; i < kTermViews.size(); ++i) {
        ImGui::SameLine();
        const bool active = shown == kTermViews[i];
        if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::SmallButton(term_buttons[i])) scene.options.terms = termsFor(kTermViews[i]);
        if (active) ImGui::PopStyleColor();
        recordRect(state, term_names[i]);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", label(kTermViews[i]), formula(kTermViews[i]));
    }

    // The conventions switch (docs/conventions.md): which code base's reading of the model is drawn.
    const std::array<std::pair<Convention, const char*>, 3> conventions{
        {{Convention::Lecture, "lecture (default)"},
         {Convention::OpenGL, "classic OpenGL fixed function"},
         {Convention::LearnOpenGL, "LearnOpenGL style"}}};
    const auto convention_label = [&](Convention c) {
        for (const auto& [value, text] : conventions)
            if (value == c) return text;
        return "?";
    };
    if (ImGui::BeginCombo("Convention", convention_label(scene.options.convention))) {
        for (const auto& [value, text] : conventions) {
            if (ImGui::Selectable(text, value == scene.options.convention)) scene.options.convention = value;
        }
        ImGui::EndCombo();
    }
    recordRect(state, "convention");
    helpMarker("Lecture: specular only where n.l > 0 and n.v > 0; classic spot with an optional soft edge. "
               "Classic OpenGL: specular gated by n.l only, per-light ambient, spot exponent, local viewer "
               "on or off. LearnOpenGL: no gate on the specular term (highlights can show on the unlit "
               "side) and a linear inner/outer spot cone (inner = cutoff - soft edge).");
    if (scene.options.convention == Convention::OpenGL) {
        ImGui::Checkbox("Local viewer", &scene.options.local_viewer);
        helpMarker("GL_LIGHT_MODEL_LOCAL_VIEWER. Off: v is one constant direction towards the viewer for the "
                   "whole object, as fixed-function OpenGL does by default.");
    }

    const std::array<SpecularApprox, 3> approxes{SpecularApprox::Pow, SpecularApprox::Schlick,
                                                 SpecularApprox::SphericalGaussian};
    if (ImGui::BeginCombo("Specular power", toString(scene.options.specular_approx))) {
        for (SpecularApprox a : approxes) {
            if (ImGui::Selectable(toString(a), a == scene.options.specular_approx)) scene.options.specular_approx = a;
        }
        ImGui::EndCombo();
    }
    helpMarker("How x^s is evaluated: pow (exact), Schlick's x/(s - s x + x), or a spherical Gaussian.");
}

void materialSection(Scene& scene, PanelState& state) {
    Material& m = selectedObject(scene, state).material;
    const auto library = materialLibrary();
    // The library sets the coefficients; the maps stay and scale them (docs/textures.md), so a
    // textured material still shows the library entry whose coefficients it has.
    const auto withMaps = [&](Material entry) {
        entry.diffuse_map = m.diffuse_map;
        entry.specular_map = m.specular_map;
        return entry;
    };
    const auto current = std::find_if(library.begin(), library.end(),
                                      [&](const NamedMaterial& nm) { return withMaps(nm.material) == m; });
    const std::string preview = current != library.end() ? std::string(current->name) : std::string("(custom)");
    if (ImGui::BeginCombo("Library", preview.c_str())) {
        for (const NamedMaterial& entry : library) {
            const std::string name(entry.name);
            if (ImGui::Selectable(name.c_str(), current != library.end() && entry.name == current->name)) {
                m = withMaps(entry.material);
                state.link_ambient_to_diffuse = m.ambient == m.diffuse;
            }
        }
        ImGui::EndCombo();
    }
    helpMarker("The classic OpenGL material table (McReynolds & Blythe). Choosing one keeps the texture maps: "
               "they scale its coefficients.");

    if (ImGui::Checkbox("Link k_a = k_d", &state.link_ambient_to_diffuse) && state.link_ambient_to_diffuse) {
        m = linkAmbientToDiffuse(m);
    }
    helpMarker("The lecture: the ambient reflectance is usually the diffuse one.");
    ImGui::BeginDisabled(state.link_ambient_to_diffuse);
    colorStrength("k_a ambient", m.ambient, 10.0, state, "Ambient reflectance k_a");
    ImGui::EndDisabled();
    if (colorStrength("k_d diffuse", m.diffuse, 10.0, state, "Diffuse reflectance k_d") && state.link_ambient_to_diffuse) {
        m = linkAmbientToDiffuse(m);
    }
    colorStrength("k_s specular", m.specular, 10.0, state, "Specular reflectance k_s");

    if (ImGui::Button("Metal (k_s = k_d)")) m = makeMetal(m);
    ImGui::SameLine();
    if (ImGui::Button("Plastic (grey k_s)")) {
        // Keep the specular strength, drop its tint (a white-ish highlight is what reads as plastic).
        const double grey = splitColor(m.specular).strength;
        m = makePlastic(m, grey > 0.0 ? std::min(grey, 1.0) : 0.5);
    }
    shininessEditor(m, state);
    roughnessEditor(m, state);
}

void lightEditor(Light& light, const Scene& scene, PanelState& state, float ui_scale) {
    const std::array<LightType, 3> kinds{LightType::Directional, LightType::Point, LightType::Spot};
    if (ImGui::BeginCombo("Kind", toString(light.type))) {
        for (LightType k : kinds) {
            if (ImGui::Selectable(toString(k), k == light.type)) light.type = k;
        }
        ImGui::EndCombo();
    }
    ImGui::Checkbox("Enabled", &light.enabled);
    colorStrength("Colour / intensity", light.color, 100.0, state, "Light intensity I_p (linear RGB)");
    if (scene.options.convention == Convention::OpenGL) {
        // Classic fixed function only: the light's own ambient a_cli, attenuated and spotted.
        colorStrength("Ambient of the light", light.ambient, 100.0, state,
                      "Per-light ambient a_cli (classic OpenGL convention): adds k_a * ambient / A(d) * spot");
    }

    if (light.type != LightType::Directional) {
        checkedVec3("Position", light.position, 0.05f, "%.3f", state, checkPosition);
        animateFieldMenu(state, lightField(state, "position"), formatRoundTrip(light.position),
                         formatRoundTrip(light.position + Vec3(2.0, 0.0, 0.0)), lightField(state, "orbit").c_str());
    }
    if (light.type != LightType::Point) {
        checkedVec3("Direction", light.direction, 0.02f, "%.3f", state, checkDirection);
        helpMarker("The way the light travels, from the light into the scene (need not be unit length).");
        if (light.type == LightType::Spot && ImGui::Button("Aim at the object")) {
            const Vec3 aim = scene.objects[clampSelection(scene, state.selected_object)].transform.translate - light.position;
            if (checkDirection(aim).empty()) light.direction = aim;
        }
    }
    if (light.type != LightType::Directional) {
        ImGui::TextUnformatted("Attenuation A(d) = a + b d + c d^2");
        const std::array<std::pair<const char*, double Attenuation::*>, 3> terms{
            {{"a constant", &Attenuation::constant}, {"b linear", &Attenuation::linear}, {"c quadratic", &Attenuation::quadratic}}};
        for (const auto& term : terms) {
            // Each coefficient is checked together with the other two: A(d) must stay > 0 for d >= 0.
            const auto member = term.second;
            Attenuation candidate = light.attenuation;
            checkedDouble(term.first, candidate.*member, 0.002f, 0.0, 1e6, "%.4f", state, [&](double v) {
                Attenuation a = light.attenuation;
                a.*member = v;
                return validateAttenuation(a);
            });
            light.attenuation = candidate;
        }
        attenuationCurve(light, scene, ui_scale, state.selected_object);
    }
    if (light.type == LightType::Spot) {
        checkedDouble("Cutoff (deg)", light.cutoff_deg, 0.1f, 0.1, 90.0, "%.2f", state,
                      [&](double v) { return checkSpotCutoff(v, light.soft_edge_deg); });
        animateFieldMenu(state, lightField(state, "cutoff_deg"), formatRoundTrip(light.cutoff_deg),
                         formatRoundTrip(std::min(90.0, light.cutoff_deg * 2.0)));
        checkedDouble("Exponent", light.exponent, 0.1f, 0.0, 1000.0, "%.2f", state, checkSpotExponent);
        checkedDouble("Soft edge (deg)", light.soft_edge_deg, 0.1f, 0.0, 90.0, "%.2f", state,
                      [&](double v) { return checkSoftEdge(v, light.cutoff_deg); });
        if (scene.options.convention == Convention::OpenGL) {
            ImGui::TextDisabled("Classic OpenGL ignores the soft edge.");
        } else if (scene.options.convention == Convention::LearnOpenGL) {
            ImGui::TextDisabled("LearnOpenGL: linear ramp from the cutoff (outer) to cutoff - soft edge (inner); "
                                "no exponent.");
        }
        helpMarker("Classic OpenGL spot: (cos angle)^exponent inside the cutoff cone, 0 outside. A soft edge > 0 "
                   "ramps smoothly from 0 at the cutoff to 1 at (cutoff - soft edge).");
    }
}

void lightsSection(Scene& scene, PanelState& state, float ui_scale) {
    colorStrength("Global ambient I_a", scene.ambient_light, 10.0, state, "Global ambient light I_a");
    ImGui::Separator();
    if (scene.lights.empty()) ImGui::TextDisabled("No lights: only the global ambient term lights the object.");
    state.selected_light = std::clamp(state.selected_light, 0, std::max(0, static_cast<int>(scene.lights.size()) - 1));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        Light& light = scene.lights[i];
        ImGui::PushID(static_cast<int>(i));
        ImGui::Checkbox("##enabled", &light.enabled);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Enable / disable this light");
        ImGui::SameLine();
        char label[64];
        std::snprintf(label, sizeof label, "Light %zu: %s", i + 1, toString(light.type));
        if (ImGui::Selectable(label, state.selected_light == static_cast<int>(i))) state.selected_light = static_cast<int>(i);
        ImGui::PopID();
    }
    // The renderer draws at most gl_interface::kMaxLights enabled lights; the panel keeps the whole
    // list within that, so every light can be enabled at once.
    const bool full = scene.lights.size() >= static_cast<std::size_t>(gl_interface::kMaxLights);
    ImGui::BeginDisabled(full);
    if (ImGui::Button("Add...")) ImGui::OpenPopup("add_light");
    if (ImGui::BeginPopup("add_light")) {
        const std::array<LightType, 3> kinds{LightType::Point, LightType::Directional, LightType::Spot};
        for (LightType k : kinds) {
            if (ImGui::Selectable(toString(k))) {
                Light light;  // scene.h's defaults: at (2,2,2), shining towards the origin
                light.type = k;
                scene.lights.push_back(light);
                state.selected_light = static_cast<int>(scene.lights.size()) - 1;
            }
        }
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(scene.lights.empty());
    if (ImGui::Button("Duplicate")) {
        const Light copy = scene.lights[static_cast<std::size_t>(state.selected_light)];
        scene.lights.insert(scene.lights.begin() + state.selected_light + 1, copy);
        ++state.selected_light;
    }
    ImGui::EndDisabled();
    ImGui::EndDisabled();
    if (full) {
        ImGui::SameLine();
        ImGui::TextDisabled("(%d lights: the most the renderer draws)", gl_interface::kMaxLights);
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(scene.lights.empty());
    if (ImGui::Button("Remove")) {
        scene.lights.erase(scene.lights.begin() + state.selected_light);
        state.selected_light = std::max(0, state.selected_light - 1);
    }
    ImGui::EndDisabled();
    if (!scene.lights.empty()) {
        ImGui::Separator();
        ImGui::PushID("selected_light");
        ImGui::PushID(state.selected_light);
        lightEditor(scene.lights[static_cast<std::size_t>(state.selected_light)], scene, state, ui_scale);
        ImGui::PopID();
        ImGui::PopID();
    }
}

int defaultDetail(MeshShape shape) {
    switch (shape) {
    case MeshShape::Sphere: return 32;
    case MeshShape::Icosphere: return 3;
    case MeshShape::Torus: return 32;
    case MeshShape::Cube: return 1;
    case MeshShape::Plane: return 8;
    case MeshShape::Obj: return 0;
    }
    return 1;
}

void objectSection(Scene& scene, PanelState& state, const PanelEnvironment& env) {
    MeshDesc& mesh = selectedObject(scene, state).mesh;
    const std::array<MeshShape, 6> shapes{MeshShape::Sphere, MeshShape::Icosphere, MeshShape::Cube,
                                          MeshShape::Torus,  MeshShape::Plane,     MeshShape::Obj};
    const ImGuiID shape_id = ImGui::GetID("Mesh");
    if (ImGui::BeginCombo("Mesh", toString(mesh.shape))) {
        for (MeshShape s : shapes) {
            if (!ImGui::Selectable(toString(s), s == mesh.shape)) continue;
            if (s == MeshShape::Obj) {
                if (mesh.obj_path.empty()) {
                    state.refused[shape_id] = "type an OBJ file's path below and press Open";
                } else {
                    mesh.shape = s;
                }
            } else {
                state.refused.erase(shape_id);
                mesh.shape = s;
                if (!checkMeshDetail(s, mesh.detail).empty()) mesh.detail = defaultDetail(s);
            }
        }
        ImGui::EndCombo();
    }
    showRefusal(state, shape_id);
    if (mesh.shape != MeshShape::Obj) {
        const DetailRange range = detailRange(mesh.shape);
        int detail = mesh.detail;
        const ImGuiID id = ImGui::GetID("Detail");
        const bool edited = ImGui::SliderInt("Detail", &detail, range.min, range.max);
        if (accept(state, id, edited, edited ? checkMeshDetail(mesh.shape, detail) : std::string())) mesh.detail = detail;
        showRefusal(state, id);
        helpMarker("Sphere: stacks (slices = 2 x stacks). Icosphere: subdivision level. Torus: rings. "
                   "Cube and plane: subdivisions per edge.");
    }

    ImGui::InputText("OBJ file", &state.obj_path_input);
    const ImGuiID open_id = ImGui::GetID("Open OBJ");
    if (ImGui::Button("Open OBJ")) {
        std::error_code ec;
        const fs::path typed(state.obj_path_input);
        const fs::path absolute = typed.empty() ? typed : fs::absolute(typed, ec);
        if (typed.empty()) {
            state.refused[open_id] = "no path typed";
        } else if (!fs::is_regular_file(absolute, ec)) {
            state.refused[open_id] = absolute.string() + ": no such file";
        } else {
            state.refused.erase(open_id);
            state.mesh_error.clear();
            mesh.shape = MeshShape::Obj;
            mesh.obj_path = absolute.lexically_normal().string();
        }
    }
    if (!env.example_objs.empty()) {
        ImGui::SameLine();
        if (ImGui::BeginCombo("##example_objs", "examples...")) {
            for (const fs::path& p : env.example_objs) {
                if (ImGui::Selectable(displayName(p).c_str())) state.obj_path_input = p.string();
            }
            ImGui::EndCombo();
        }
    }
    showRefusal(state, open_id);
    if (mesh.shape == MeshShape::Obj) ImGui::TextDisabled("Showing %s", mesh.obj_path.c_str());
    if (!state.mesh_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorTextColour());
        ImGui::TextWrapped("%s", state.mesh_error.c_str());
        ImGui::PopStyleColor();
    }

    ImGui::Separator();
    Transform& t = selectedObject(scene, state).transform;
    checkedVec3("Translate", t.translate, 0.02f, "%.3f", state, checkPosition);
    checkedVec3("Rotate (deg)", t.rotate_deg, 0.5f, "%.1f", state, checkAngles);
    Vec3 scale = t.scale;
    if (checkedVec3("Scale", scale, 0.01f, "%.3f", state, checkScale)) {
        if (state.uniform_scale) {
            // Spread the one component that changed to all three.
            const double changed = scale.x != t.scale.x ? scale.x : scale.y != t.scale.y ? scale.y : scale.z;
            scale = Vec3{changed};
        }
        t.scale = scale;
    }
    ImGui::Checkbox("Uniform scale", &state.uniform_scale);
    helpMarker("Non-uniform scale shows why normals need the inverse transpose of the model matrix.");
    ImGui::SameLine();
    if (ImGui::Button("Reset transform")) t = Transform{};
}

void cameraSection(Scene& scene, PanelState& state, PanelRequests& requests) {
    ImGui::TextDisabled("Viewport: left drag orbits, right/middle drag pans, wheel zooms, right click: menu.");
    Camera& c = scene.camera;
    const ImGuiID fov_id = ImGui::GetID("Field of view");
    double fov = c.fov_deg;
    const double fov_min = 5.0, fov_max = 150.0;
    const bool fov_edited = ImGui::SliderScalar("Field of view", ImGuiDataType_Double, &fov, &fov_min, &fov_max, "%.1f deg");
    if (accept(state, fov_id, fov_edited, fov_edited ? checkFieldOfView(fov) : std::string())) c.fov_deg = fov;
    animateFieldMenu(state, "camera.fov_deg", formatRoundTrip(c.fov_deg), formatRoundTrip(std::min(120.0, c.fov_deg * 2.0)));
    showRefusal(state, fov_id);
    checkedVec3("Eye", c.eye, 0.02f, "%.3f", state, [&](const Vec3& v) { return checkCameraFrame(v, c.target, c.up); });
    animateFieldMenu(state, "camera.orbit", "0", "360");
    checkedVec3("Target", c.target, 0.02f, "%.3f", state, [&](const Vec3& v) { return checkCameraFrame(c.eye, v, c.up); });
    checkedVec3("Up", c.up, 0.01f, "%.3f", state, [&](const Vec3& v) { return checkCameraFrame(c.eye, c.target, v); });
    checkedDouble("Near", c.near, 0.001f, 1e-4, 1e6, "%.4g", state, [&](double v) { return checkClipPlanes(v, c.far); });
    checkedDouble("Far", c.far, 0.5f, 1e-4, 1e9, "%.4g", state, [&](double v) { return checkClipPlanes(c.near, v); });
    if (ImGui::Button("Reset camera (R)")) requests.reset_camera = true;
}

void viewSection(Scene& scene, ViewSettings& view, PanelState& state, const PanelEnvironment& env, PanelRequests& requests) {
    float background[3] = {static_cast<float>(scene.background.x), static_cast<float>(scene.background.y),
                           static_cast<float>(scene.background.z)};
    const ImGuiID bg_id = ImGui::GetID("Background");
    const bool bg_edited = ImGui::ColorEdit3("Background", background, ImGuiColorEditFlags_Float);
    const Vec3 bg{background[0], background[1], background[2]};
    if (accept(state, bg_id, bg_edited, bg_edited ? checkColor(bg) : std::string())) scene.background = bg;
    showRefusal(state, bg_id);
    ImGui::Checkbox("Light markers (L)", &view.light_markers);
    ImGui::Checkbox("sRGB output for saved images", &scene.srgb_output);
    helpMarker("Colours are linear. Off: PNGs store the linear values (as the preset format's default). "
               "On: the sRGB curve is applied when an image is written.");

    ImGui::Separator();
    ImGui::TextUnformatted("Screenshot of the viewport");
    char window_label[64];
    std::snprintf(window_label, sizeof window_label, "Viewport size (%d x %d)", env.viewport_width, env.viewport_height);
    if (ImGui::RadioButton(window_label, !view.screenshot_custom_size)) view.screenshot_custom_size = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("Custom", view.screenshot_custom_size)) view.screenshot_custom_size = true;
    if (view.screenshot_custom_size) {
        int size[2] = {view.screenshot_width, view.screenshot_height};
        const ImGuiID id = ImGui::GetID("Size (px)");
        const bool edited = ImGui::InputInt2("Size (px)", size);
        const std::string problem = checkImageSize(size[0], size[1]);
        if (accept(state, id, edited, edited ? problem : std::string())) {
            view.screenshot_width = size[0];
            view.screenshot_height = size[1];
        }
        showRefusal(state, id);
    }
    ImGui::InputText("Folder", &view.screenshot_folder);
    helpMarker("Where screenshots go; empty means the current working directory.");
    if (ImGui::Button("Take screenshot (S)")) requests.screenshot = true;
    if (!env.last_screenshot.empty()) ImGui::TextDisabled("Last: %s", env.last_screenshot.c_str());
}

}  // namespace

PanelRequests drawPanel(Scene& scene, PanelState& state, ViewSettings& view, const PanelEnvironment& env,
                        ImVec2 area_min, ImVec2 area_size, float ui_scale, float& panel_left) {
    PanelRequests requests;
    state.widget_rects.clear();
    // Widths scale with the UI (fonts): a layout saved at another DPI is widened to the minimum.
    const float min_width = std::min(area_size.x, 340.0f * ui_scale);
    const float max_width = std::max(min_width, area_size.x * 0.7f);
    ImGui::SetNextWindowPos(ImVec2(area_min.x + area_size.x, area_min.y), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(std::clamp(430.0f * ui_scale, min_width, max_width), area_size.y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(min_width, area_size.y), ImVec2(max_width, area_size.y));
    ImGui::Begin("Controls", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    panel_left = ImGui::GetWindowPos().x;
    state.widget_rects["panel"] = WidgetRect{ImGui::GetWindowPos().x, ImGui::GetWindowPos().y,
                                             ImGui::GetWindowSize().x, ImGui::GetWindowSize().y};
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.0f);

    if (ImGui::CollapsingHeader("Preset", ImGuiTreeNodeFlags_DefaultOpen)) presetSection(scene, env, requests);
    if (ImGui::CollapsingHeader("Shading and model", ImGuiTreeNodeFlags_DefaultOpen)) shadingSection(scene, state);
    if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) {
        materialSection(scene, state);
        textureSlotsSection(scene, state, env.resolved, env.default_filter, ui_scale);
    }
    if (state.same_material_for_all) shareMaterial(scene, state.selected_object);
    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) lightsSection(scene, state, ui_scale);
    const bool show_objects = std::exchange(state.open_objects, false);
    if (show_objects) ImGui::SetNextItemOpen(true);
    if (ImGui::CollapsingHeader("Objects")) {
        if (show_objects) ImGui::SetScrollHereY(0.0f);  // the flagged object comes into view
        objectsSection(scene, state, env.resolved, requests);
    }
    if (ImGui::CollapsingHeader("Object")) objectSection(scene, state, env);
    if (ImGui::CollapsingHeader("Camera")) cameraSection(scene, state, requests);
    if (ImGui::CollapsingHeader("View and screenshot")) viewSection(scene, view, state, env, requests);

    ImGui::PopItemWidth();
    ImGui::End();
    return requests;
}

}  // namespace shadelab::app
