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

// The viewport screenshot of a split layout: each pane of `instruments` rendered offscreen at its
// share of `width` x `height` and pasted where the window shows it (`viewport`: the whole viewport in
// framebuffer pixels), the |A - B| pane as its heat map on the scale its pane shows. The gaps keep
// scene A's background colour.
Image renderSplitScreenshot(InstrumentHost& instruments, Renderer& main, const Scene& a, const PanePixels& viewport,
                            const ResolvedObjs& obj, int width, int height);

}  // namespace shadelab::app
