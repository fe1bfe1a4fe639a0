// The explorer's screenshots (screenshots.h). Every file goes through the core's writer
// (shadelab/file_writer.h via writePng); a failure is shown, never dropped.
#include "screenshots.h"
#include "platform_files.h"

#include "explorer_app.h"

#include "shadelab/file_writer.h"

#include <cstdio>
#include <iostream>
#include <system_error>

namespace shadelab::app {

namespace fs = std::filesystem;

Image renderSplitScreenshot(InstrumentHost& instruments, Renderer& main, SceneView view, const PanePixels& viewport,
                            int width, int height) {
    const Scene& a = view.scene;
    const std::vector<Scene> scenes = instruments.paneScenes(a);
    std::vector<PanePixels> panes;
    for (std::size_t i = 0; i < instruments.panes().size(); ++i) panes.push_back(instruments.panePixels(static_cast<int>(i)));
    Image shot;
    shot.width = width;
    shot.height = height;
    const glm::vec4 gap(a.background.x, a.background.y, a.background.z, 1.0f);
    shot.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), gap);
    const std::vector<ScreenshotTile> tiles = screenshotTiles(panes, viewport, width, height);
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const ScreenshotTile& tile = tiles[i];
        if (i < scenes.size()) {
            Renderer& renderer = instruments.paneRenderer(static_cast<int>(i), main);
            pasteTile(shot, renderer.renderImage({scenes[i], view.resolved}, tile.width, tile.height), tile);
            continue;
        }
        // A pane without a scene (the |A - B| heat map): its instrument's picture at this tile's size.
        if (const std::optional<Image> picture = instruments.screenshotPane(i, tile.width, tile.height, InstrumentContext{a, main, view.resolved}))
            pasteTile(shot, *picture, tile);
    }
    return shot;
}

void ExplorerApp::takeViewportScreenshot() {
    shots_.requested = false;
    const int width = view_.screenshot_custom_size ? view_.screenshot_width : viewport_.pixels.width;
    const int height = view_.screenshot_custom_size ? view_.screenshot_height : viewport_.pixels.height;
    if (width <= 0 || height <= 0) {
        status_.message = "No screenshot: the viewport is empty";
        return;
    }
    fs::path path;
    try {
        const Image image = instruments_.panes().size() > 1
                                ? renderSplitScreenshot(instruments_, renderer_, {scene_, resolvedObjects()}, viewport_.pixels, width, height)
                                : renderer_.renderImage({scene_, resolvedObjects()}, width, height);
        // Claimed with O_EXCL: a name another process (or an earlier screenshot) took is never reused.
        const fs::path folder = view_.screenshot_folder.empty() ? fs::current_path() : fs::path(view_.screenshot_folder);
        path = claimNumberedFile(folder, "shadelab", ".png");
        writePng(image, path, scene_.srgb_output);
        platform_files::fileWritten(path);
        shots_.last_path = path.string();
        status_.message = "Screenshot " + std::to_string(width) + "x" + std::to_string(height) + " written to " + path.string();
        std::cout << "shadelab: screenshot written to " << path.string() << std::endl;
    } catch (const std::exception& e) {
        std::error_code ec;
        if (!path.empty() && fs::file_size(path, ec) == 0) fs::remove(path, ec);  // give the claimed name back
        dialogs_.errors.push_back(std::string("Cannot write the screenshot.\n\n") + e.what());
        status_.message = std::string("No screenshot: ") + e.what();
    }
}

bool ExplorerApp::writeWindowScreenshot(int fb_width, int fb_height) {
    try {
        const Image image = readBackBuffer(fb_width, fb_height);
        writePng(image, *options_.window_screenshot, false);  // what the window shows, byte for byte
        const float s = glue_.fbScale();
        std::printf("shadelab: window screenshot written to %s\n", options_.window_screenshot->string().c_str());
        // Machine-readable layout in PNG pixels (top-left origin), for the window tests.
        std::printf("shadelab: layout viewport=%d,%d,%d,%d framebuffer=%dx%d display=%s\n",
                    static_cast<int>(viewport_.rect.x * s), static_cast<int>(viewport_.rect.y * s),
                    static_cast<int>(viewport_.rect.z * s), static_cast<int>(viewport_.rect.w * s), fb_width, fb_height,
                    scene_.srgb_output ? "srgb" : "linear");
        std::fflush(stdout);
        return true;
    } catch (const std::exception& e) {
        std::cerr << "shadelab: cannot write the window screenshot: " << e.what() << "\n";
        return false;
    }
}

}  // namespace shadelab::app
