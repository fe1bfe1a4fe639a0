// ui_font.h — the characters the explorer and the instruments' demo load from the UI font
// (uiFontPath, font_lookup.h): Latin-1, Greek, general punctuation, arrows and mathematical operators,
// which the formulas and messages use (· ² α β θ Σ − ≤ ≥ ∘).
#pragma once

#include <imgui.h>

#include <array>

namespace shadelab::app {

// The UI font's size at UI scale 1, in pixels.
inline constexpr float kUiFontPixels = 15.0f;

// Pairs of first and last code points, ended by 0, as ImFontAtlas::AddFontFromFileTTF takes them. The
// atlas keeps the pointer, so the array lives for the whole program.
inline constexpr std::array<ImWchar, 11> kUiGlyphRanges{0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E,
                                                        0x2190, 0x21FF, 0x2200, 0x22FF, 0};

}  // namespace shadelab::app
