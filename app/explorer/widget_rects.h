// widget_rects.h — where some widgets were drawn in the last frame, in window coordinates.
//
// The explorer writes these to the hidden --layout-file so the window tests can click the real
// controls (the shininess slider, the shading and model radio buttons, the quit dialog's buttons)
// with xdotool instead of guessing positions.
#pragma once

#include <map>
#include <string>

namespace shadelab::app {

struct WidgetRect {
    float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;
};
using WidgetRects = std::map<std::string, WidgetRect>;

}  // namespace shadelab::app
