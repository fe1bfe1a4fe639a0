// screenshots.h — the explorer's screenshots. Two kinds:
//   - the viewport (S, File menu): the scene rendered offscreen at the viewport's size (or the size
//     the panel sets), every pane of a split layout at its place, written as the next free
//     shadelab-N.png in the screenshot folder (ExplorerApp::takeViewportScreenshot);
//   - the whole window, panel included, from the back buffer after the last scripted frame
//     (--window-screenshot; ExplorerApp::writeWindowScreenshot).
// The ExplorerApp members are defined in screenshots.cpp; the split picture is assembled here.
#pragma once

#include "instrument_host.h"

#include "shadelab/image.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <string>

namespace shadelab::app {

struct ScreenshotState {
    bool requested = false;  // taken after the frame's ImGui pass
    std::string last_path;   // the last viewport screenshot written (the panel shows it)
};

// The viewport screenshot of a split layout of scene A (`view`): each pane of `instruments` rendered
// offscreen at its share of `width` x `height` and pasted where the window shows it (`viewport`: the
// whole viewport in framebuffer pixels), a pane without a scene as its instrument's picture (the
// |A - B| heat map on the scale its pane shows). The gaps keep scene A's background colour.
Image renderSplitScreenshot(InstrumentHost& instruments, Renderer& main, SceneView view, const PanePixels& viewport,
                            int width, int height);

}  // namespace shadelab::app
