// image_view.h — shows a small shadelab::Image inside an ImGui window, one filled rectangle per pixel
// (ImDrawList), so no GL texture is created outside the core. Meant for thumbnails of a few hundred
// pixels a side (a 128 x 96 image is 12 288 rectangles).
//
// Contract: call between ImGui::Begin and ImGui::End. Reserves `size` at the cursor like an image
// widget; values are shown clamped to [0, 1] (NaN as black), as an 8-bit display shows them, with the
// sRGB curve applied when `srgb` is true. Images larger than kMaxImageViewPixels are refused with a
// line of text instead of being drawn.
#pragma once

#include "shadelab/image.h"

#include <imgui.h>

namespace shadelab::instruments {

inline constexpr int kMaxImageViewPixels = 256 * 256;

void drawImage(const char* id, const Image& image, ImVec2 size, bool srgb = false);

}  // namespace shadelab::instruments
