#include "image_view.h"

#include "shadelab/srgb.h"

#include <algorithm>
#include <cmath>

namespace shadelab::instruments {

namespace {

int displayLevel(float value, bool srgb) {
    float v = std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
    if (srgb) v = srgbEncode(v);
    return static_cast<int>(std::lround(v * 255.0f));
}

}  // namespace

void drawImage(const char* id, const Image& image, ImVec2 size, bool srgb) {
    const long long pixels = static_cast<long long>(image.width) * image.height;
    if (image.width <= 0 || image.height <= 0 || pixels > kMaxImageViewPixels ||
        image.pixels.size() != static_cast<std::size_t>(pixels)) {
        ImGui::Text("(image %dx%d cannot be shown here)", image.width, image.height);
        return;
    }
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, size);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const float sx = size.x / static_cast<float>(image.width);
    const float sy = size.y / static_cast<float>(image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const auto& p = image.at(x, y);
            const ImU32 colour = IM_COL32(displayLevel(p.r, srgb), displayLevel(p.g, srgb), displayLevel(p.b, srgb), 255);
            const ImVec2 a(origin.x + x * sx, origin.y + y * sy);
            list->AddRectFilled(a, ImVec2(a.x + sx, a.y + sy), colour);
        }
    }
}

}  // namespace shadelab::instruments
