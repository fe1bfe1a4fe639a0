// animate_window.h — motion for slides from the explorer, in two tools that never edit the scene:
//
//  * "Animate this field..." (the context menu of a slider in the panel, widgets.h's
//    animateFieldMenu) opens a small window: field, from, to, frames, output (.gif or a numbered
//    pattern such as frames-%03d.png) and size. Render plans the frames from a COPY of the current
//    scene with the same code as `shadelab-render --animate` (common/animation_job.h: animation.h's
//    planAnimation and the GIF writer) and renders a few of them per UI frame on a renderer of its own,
//    with a progress bar, so the explorer stays responsive; Cancel stops it (numbered frames already
//    written stay).
//  * "Record viewport" (View menu) keeps the viewport's pixels of every drawn frame, at the viewport's
//    size, until it is chosen again, then writes them as one GIF through the same writer. A frame is
//    kept at most every 40 ms (25 per second), and recording stops by itself at kMaxRecordedFrames
//    frames or kMaxRecordedBytes of pixels (the GIF is then written all the same).
//
// Call draw() between ImGui::NewFrame() and ImGui::Render(); afterSceneDrawn() right after the scene
// was drawn into the back buffer, before ImGui draws over it.
#pragma once

#include "common/animation_job.h"
#include "compare_scenes.h"
#include "panel.h"
#include "widget_rects.h"

#include "shadelab/gif_writer.h"
#include "shadelab/renderer.h"
#include "shadelab/scene.h"

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace shadelab::app {

class SlideTools {
public:
    static constexpr int kMaxRecordedFrames = 250;                              // 10 s at 25 frames per second
    static constexpr std::size_t kMaxRecordedBytes = std::size_t(512) << 20;  // 512 MiB of RGB frames

    SlideTools();
    ~SlideTools();

    // Opens the Animate window for `request` (it keeps the output, size and frames last used). The
    // field is named as `scene`'s preset names it: a one-object scene is written as a version-1
    // preset, whose material is "material", not "objects[0].material".
    void openAnimate(const AnimateFieldRequest& request, const Scene& scene);
    // The View menu's entries (inside BeginMenu/EndMenu).
    void drawMenuItems();
    // Records the last menu item's place as `name` for the window tests (the View menu's title, the
    // theme's entry): the menu bar is drawn before anything else keeps rectangles.
    void noteMenuItem(const char* name);
    // The Animate window, its progress and the recorder's notice. `scene` is copied for a render, never
    // edited; `base_dir` resolves relative OBJ paths, `source_name` prefixes the preset's messages;
    // `viewport_w`, `viewport_h` (pixels) propose the size. Returns true while work is going on (the
    // explorer then keeps drawing frames).
    bool draw(const Scene& scene, const std::filesystem::path& base_dir, const std::string& source_name, int viewport_w,
              int viewport_h, float ui_scale, bool windows_hidden);
    // Keeps the viewport `pixels` of the frame just drawn, when recording.
    void afterSceneDrawn(const PanePixels& pixels);
    bool recording() const { return recording_; }
    // What the tools last finished or refused ("wrote /tmp/a.gif (...)"), once, for the status line.
    std::optional<std::string> takeMessage();
    // Starts or stops the recording (View menu). A recording goes to the next free
    // recording-NNN.gif in `folder` (the screenshot folder; empty: the current directory).
    void toggleRecording();
    void setRecordingFolder(const std::filesystem::path& folder) { record_folder_ = folder; }
    // Where the Animate window's inputs were drawn this frame (window coordinates), for the window tests.
    const WidgetRects& widgetRects() const { return rects_; }

private:
    void animateWindow(const Scene& scene, const std::filesystem::path& base_dir, const std::string& source_name,
                       int viewport_w, int viewport_h, float ui_scale);
    void startRender(const Scene& scene, const std::filesystem::path& base_dir, const std::string& source_name);
    void stopRecording();
    void say(std::string text) {
        message_ = std::move(text);
        message_new_ = true;
        settle_frames_ = 3;
    }

    // The Animate window's inputs.
    bool open_ = false;
    std::string field_, from_, to_;
    std::string output_ = "animation.gif";
    int frames_ = 30;
    int fps_ = 25;
    int width_ = 0, height_ = 0;  // 0: the viewport's size when the window opens
    std::string error_;           // why the last Render was refused or failed
    WidgetRects rects_;
    std::string message_;
    bool message_new_ = false;
    int settle_frames_ = 0;  // frames still to draw after a message, so the window fits it
    // A render in progress.
    std::unique_ptr<AnimationJob> job_;
    std::unique_ptr<Renderer> renderer_;  // built on the first Render, kept for the next
    // The recording.
    bool recording_ = false;
    std::unique_ptr<GifWriter> recorded_;
    std::size_t recorded_bytes_ = 0;
    int recorded_w_ = 0, recorded_h_ = 0;
    std::chrono::steady_clock::time_point last_capture_{};
    std::filesystem::path record_folder_;
    std::filesystem::path record_path_;
};

}  // namespace shadelab::app
