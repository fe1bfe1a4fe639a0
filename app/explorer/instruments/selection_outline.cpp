#include "selection_outline.h"

#include <algorithm>
#include <exception>
#include <limits>

namespace shadelab::app {

namespace {

constexpr ImU32 kOutlineColour = IM_COL32(255, 160, 40, 255);
constexpr int kOutlineWidth = 2;  // framebuffer pixels, inside the object's edge

}  // namespace

void SelectionOutline::drawMenuItems(Scene&) {
    ImGui::MenuItem("Outline the selection (click selects)", nullptr, &enabled_);
}

bool SelectionOutline::current(const PaneIds& pane, const Scene& scene, const ResolvedObjs& obj, int width, int height) const {
    return pane.width == width && pane.height == height && pane.obj == obj && pane.scene == scene;
}

bool SelectionOutline::renderIds(std::size_t pane, const Scene& scene, Renderer& main, const ResolvedObjs& obj) {
    const PanePixels& pixels = split_.pixels()[pane];
    if (panes_.size() <= pane) panes_.resize(pane + 1);
    PaneIds ids{scene, obj, pixels.width, pixels.height, {}, std::nullopt, {}, false};
    try {
        ids.ids = split_.paneRenderer(static_cast<int>(pane), main).renderDebug({scene, obj}, pixels.width, pixels.height).polygon;
        error_.clear();
    } catch (const std::exception& e) {
        ids.failed = true;  // not tried again until the scene changes; the explorer's own draw reports it
        error_ = e.what();
    }
    panes_[pane] = std::move(ids);
    return !panes_[pane]->failed;
}

std::optional<ClickPick> SelectionOutline::click(double x, double y, const InstrumentContext& context) {
    const Scene& a = context.scene;
    ClickPick result;
    const std::vector<PaneRect>& panes = split_.panes();
    const std::optional<int> pane = paneAt(panes, x, y);
    if (!pane) return result;
    const std::size_t i = static_cast<std::size_t>(*pane);
    const std::vector<Scene> scenes = split_.paneScenes(a);
    if (i >= scenes.size() || i >= split_.pixels().size()) return result;  // the |A - B| pane shows no scene
    const PanePixels& pixels = split_.pixels()[i];
    const std::optional<PanePixel> pixel = pixelInPane(panes[i], pixels, x, y);
    if (!pixel) return result;
    const bool cached =
        i < panes_.size() && panes_[i] && current(*panes_[i], scenes[i], context.obj, pixels.width, pixels.height);
    if ((!cached || panes_[i]->failed) && !renderIds(i, scenes[i], context.main, context.obj)) {
        result.error = "Select: " + error_;
        return result;
    }
    result.on_scene_pane = true;
    result.object = objectAtPixel(panes_[i]->ids, pixel->x, pixel->y);
    return result;
}

bool SelectionOutline::idlePending(const InstrumentContext& context) const {
    const Scene& a = context.scene;
    if (!enabled_ || hidden_ || !settled_ || a.objects.size() < 2) return false;
    const std::vector<Scene> scenes = split_.paneScenes(a);
    const std::size_t count = std::min(scenes.size(), split_.pixels().size());
    for (std::size_t i = 0; i < count; ++i) {
        const PanePixels& pixels = split_.pixels()[i];
        if (pixels.width <= 0 || pixels.height <= 0) continue;
        if (i >= panes_.size() || !panes_[i] || !current(*panes_[i], scenes[i], context.obj, pixels.width, pixels.height))
            return true;
    }
    return false;
}

bool SelectionOutline::idleWork(const InstrumentContext& context) {
    if (!idlePending(context)) return false;
    const Scene& a = context.scene;
    const std::vector<Scene> scenes = split_.paneScenes(a);
    const std::size_t count = std::min(scenes.size(), split_.pixels().size());
    bool rendered = false;
    for (std::size_t i = 0; i < count; ++i) {
        const PanePixels& pixels = split_.pixels()[i];
        if (pixels.width <= 0 || pixels.height <= 0) continue;
        if (i < panes_.size() && panes_[i] && current(*panes_[i], scenes[i], context.obj, pixels.width, pixels.height)) continue;
        rendered |= renderIds(i, scenes[i], context.main, context.obj);
        updateRuns(*panes_[i]);
    }
    return rendered;
}

void SelectionOutline::updateRuns(PaneIds& pane) const {
    if (pane.outlined == selected_) return;
    pane.runs = pane.failed ? std::vector<PixelRun>{} : outlineRuns(pane.ids, selected_, kOutlineWidth);
    pane.outlined = selected_;
}

void SelectionOutline::drawWindow(InstrumentFrame& frame) {
    for (auto it = rects_.begin(); it != rects_.end();) it = it->first.rfind("selection.", 0) == 0 ? rects_.erase(it) : std::next(it);
    hidden_ = frame.windows_hidden;
    if (!enabled_ || hidden_) return;
    // The id images are rendered by refresh(), when the explorer is idle; here only the selection's
    // outline is brought up to date in the images there are (a change of selection costs no render).
    for (std::optional<PaneIds>& pane : panes_)
        if (pane) updateRuns(*pane);
}

void SelectionOutline::drawPane(const PaneView& pane, PaneLayer layer) {
    // One object is the selection by itself: no outline over the lone object of a teaching picture.
    if (layer != PaneLayer::Lines || pane.scene == nullptr || !enabled_ || hidden_ || pane.scene->objects.size() < 2) return;
    if (pane.index >= panes_.size() || !panes_[pane.index] || pane.index >= split_.pixels().size()) return;
    const PaneIds& ids = *panes_[pane.index];
    // A stale image (the scene has changed since) draws nothing rather than an outline in the wrong place.
    if (ids.failed || ids.outlined != selected_ || ids.runs.empty() || !(ids.scene == *pane.scene)) return;
    // Id pixels to window units: the pane's rectangle spans its pixels (pane_split.h).
    const float sx = pane.rect.w / static_cast<float>(ids.ids.width);
    const float sy = pane.rect.h / static_cast<float>(ids.ids.height);
    float min_x = std::numeric_limits<float>::max(), min_y = min_x, max_x = -min_x, max_y = -min_x;
    for (const PixelRun& run : ids.runs) {
        const ImVec2 from(pane.rect.x + static_cast<float>(run.x) * sx, pane.rect.y + static_cast<float>(run.y) * sy);
        const ImVec2 to(from.x + static_cast<float>(run.length) * sx, from.y + sy);
        pane.list->AddRectFilled(from, to, kOutlineColour);
        min_x = std::min(min_x, from.x);
        min_y = std::min(min_y, from.y);
        max_x = std::max(max_x, to.x);
        max_y = std::max(max_y, to.y);
    }
    // For the window tests: where the outline of which object lies ("selection.<index>.pane<N>").
    rects_["selection." + std::to_string(selected_) + ".pane" + std::to_string(pane.index)] =
        WidgetRect{min_x, min_y, max_x - min_x, max_y - min_y};
}

}  // namespace shadelab::app
