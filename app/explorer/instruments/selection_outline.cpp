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
    return pane.ids.width == width && pane.ids.height == height && pane.obj == obj && pane.scene == scene;
}

ClickPick SelectionOutline::pick(double x, double y, const Scene& a, Renderer& main, const ResolvedObjs& obj) {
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
    if (panes_.size() < panes.size()) panes_.resize(panes.size());
    std::optional<PaneIds>& cached = panes_[i];
    if (!cached || !current(*cached, scenes[i], obj, pixels.width, pixels.height)) {
        try {
            DebugImages images = split_.paneRenderer(*pane, main).renderDebug(scenes[i], pixels.width, pixels.height, obj);
            cached = PaneIds{scenes[i], obj, std::move(images.polygon), std::nullopt, {}};
        } catch (const std::exception& e) {
            cached.reset();
            result.error = e.what();
            return result;
        }
    }
    result.on_scene_pane = true;
    result.object = objectAtPixel(cached->ids, pixel->x, pixel->y);
    return result;
}

void SelectionOutline::drawWindow(InstrumentFrame& frame) {
    for (auto it = rects_.begin(); it != rects_.end();) it = it->first.rfind("selection.", 0) == 0 ? rects_.erase(it) : std::next(it);
    hidden_ = frame.windows_hidden;
    if (!enabled_ || hidden_) return;
    const std::vector<Scene> scenes = split_.paneScenes(frame.scene);
    const std::size_t count = std::min(scenes.size(), split_.pixels().size());
    panes_.resize(std::max(panes_.size(), count));
    for (std::size_t i = 0; i < count; ++i) {
        const PanePixels& pixels = split_.pixels()[i];
        std::optional<PaneIds>& cached = panes_[i];
        if (pixels.width <= 0 || pixels.height <= 0) {
            cached.reset();
            continue;
        }
        if (!cached || !current(*cached, scenes[i], frame.obj, pixels.width, pixels.height)) {
            // Stale: hidden until the scene holds still, then rendered once.
            if (!settled_) {
                cached.reset();
                continue;
            }
            try {
                DebugImages images =
                    split_.paneRenderer(static_cast<int>(i), frame.main).renderDebug(scenes[i], pixels.width, pixels.height, frame.obj);
                cached = PaneIds{scenes[i], frame.obj, std::move(images.polygon), std::nullopt, {}};
                error_.clear();
            } catch (const std::exception& e) {
                cached.reset();  // the explorer's own draw reports a mesh it cannot build
                error_ = e.what();
                continue;
            }
        }
        if (cached->outlined != selected_) {
            cached->runs = outlineRuns(cached->ids, selected_, kOutlineWidth);
            cached->outlined = selected_;
        }
    }
    for (std::size_t i = count; i < panes_.size(); ++i) panes_[i].reset();
}

void SelectionOutline::drawPane(const PaneView& pane, PaneLayer layer) {
    if (layer != PaneLayer::Lines || pane.scene == nullptr || !enabled_ || hidden_) return;
    if (pane.index >= panes_.size() || !panes_[pane.index] || pane.index >= split_.pixels().size()) return;
    const PaneIds& ids = *panes_[pane.index];
    if (ids.outlined != selected_ || ids.runs.empty() || !(ids.scene == *pane.scene)) return;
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
