// animate_window.cpp — see animate_window.h.
#include "animate_window.h"
#include "platform_files.h"

#include "glfw_window.h"
#include "widgets.h"

#include "shadelab/file_writer.h"
#include "shadelab/preset.h"

#include <nlohmann/json.hpp>

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <iostream>

namespace shadelab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Time spent rendering animation frames per UI frame: the window keeps answering while they render.
constexpr std::chrono::milliseconds kRenderBudget{40};
// Frames kept at most this often while recording (the GIF plays at 25 frames per second).
constexpr std::chrono::milliseconds kCaptureInterval{40};
constexpr int kRecordedDelayCs = 4;  // hundredths of a second per GIF frame: the capture interval

}  // namespace

SlideTools::SlideTools() = default;
SlideTools::~SlideTools() = default;

std::optional<std::string> SlideTools::takeMessage() {
    if (!message_new_) return std::nullopt;
    message_new_ = false;
    return message_;
}

void SlideTools::openAnimate(const AnimateFieldRequest& request, const Scene& scene) {
    if (job_) return;  // a render is running: its inputs stay as they were
    open_ = true;
    field_ = request.field;
    const std::string first_object = "objects[0].";
    if (field_.rfind(first_object, 0) == 0) {
        try {
            if (!nlohmann::json::parse(presetToJson(scene)).contains("objects")) field_ = field_.substr(first_object.size());
        } catch (const std::exception&) {
            // A scene the preset writer refuses: planAnimation will say why when Render is pressed.
        }
    }
    from_ = request.from;
    to_ = request.to;
    error_.clear();
}

void SlideTools::noteMenuItem(const char* name) { recordItem(rects_, name); }

void SlideTools::drawMenuItems() {
    if (ImGui::MenuItem(recording_ ? "Stop recording the viewport" : "Record viewport (GIF)", nullptr, recording_)) {
        toggleRecording();
    }
    recordItem(rects_, "record.menu_item");
}

bool SlideTools::draw(const Scene& scene, const fs::path& base_dir, const std::string& source_name, int viewport_w,
                      int viewport_h, float ui_scale, bool windows_hidden) {
    if (job_) {
        // A few frames per UI frame, within the budget; at least one so the render always advances.
        const Clock::time_point start = Clock::now();
        try {
            do {
                job_->renderNext(*renderer_);
            } while (!job_->allRendered() && Clock::now() - start < kRenderBudget);
            if (job_->allRendered()) {
                std::string written = job_->finish();
                for (const fs::path& file : job_->writtenFiles()) platform_files::fileWritten(file);
                if (!written.empty() && written.back() == '\n') written.pop_back();
                say(written);
                std::cout << "shadelab: " << message_ << std::endl;
                job_.reset();
            }
        } catch (const std::exception& e) {
            error_ = std::string("Render failed: ") + e.what();
            say(error_);
            std::cerr << "shadelab: " << error_ << "\n";
            job_.reset();
        }
    }
    if (open_ && !windows_hidden) animateWindow(scene, base_dir, source_name, viewport_w, viewport_h, ui_scale);
    else std::erase_if(rects_, [](const auto& entry) { return entry.first.rfind("animate.", 0) == 0; });
    if (settle_frames_ > 0) --settle_frames_;
    return job_ != nullptr || recording_ || settle_frames_ > 0;
}

void SlideTools::animateWindow(const Scene& scene, const fs::path& base_dir, const std::string& source_name,
                               int viewport_w, int viewport_h, float ui_scale) {
    if (width_ <= 0 || height_ <= 0) {
        width_ = std::max(16, viewport_w);
        height_ = std::max(16, viewport_h);
    }
    ImGui::SetNextWindowPos(ImVec2(60.0f * ui_scale, 80.0f * ui_scale), ImGuiCond_FirstUseEver);
    // Sized to its contents: the message under the buttons changes length.
    ImGui::SetNextWindowSizeConstraints(ImVec2(440.0f * ui_scale, 0.0f), ImVec2(440.0f * ui_scale, 1.0e6f));
    if (!ImGui::Begin("Animate this field", &open_, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    const bool busy = job_ != nullptr;
    if (busy) ImGui::BeginDisabled();
    ImGui::InputText("Field", &field_);
    recordItem(rects_, "animate.field");
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("A preset field as shadelab-render --animate takes it: objects[0].material.shininess,\n"
                          "lights[0].color, camera.fov_deg; or lights[N].orbit / camera.orbit in degrees.");
    }
    ImGui::InputText("From", &from_);
    ImGui::InputText("To", &to_);
    ImGui::InputInt("Frames", &frames_);
    frames_ = std::clamp(frames_, 1, kMaxAnimationFrames);
    ImGui::InputInt("Frames per second", &fps_);
    fps_ = std::clamp(fps_, 1, 100);
    ImGui::InputText("Output", &output_);
    recordItem(rects_, "animate.output");
    ImGui::TextDisabled("A .gif, or numbered images such as frames-%%03d.png");
    int size[2] = {width_, height_};
    if (ImGui::InputInt2("Size (pixels)", size)) {
        width_ = std::clamp(size[0], 1, 8192);
        height_ = std::clamp(size[1], 1, 8192);
    }
    if (ImGui::Button("Render")) startRender(scene, base_dir, source_name);
    recordItem(rects_, "animate.render");
    if (busy) ImGui::EndDisabled();
    if (job_) {
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            say("Animation cancelled after " + std::to_string(job_->framesDone()) + " frames");
            job_.reset();
        }
    }
    if (job_) {
        const float done = static_cast<float>(job_->framesDone()) / static_cast<float>(std::max(1, job_->frameCount()));
        const std::string label = std::to_string(job_->framesDone()) + " / " + std::to_string(job_->frameCount()) + " frames";
        ImGui::ProgressBar(done, ImVec2(-1.0f, 0.0f), label.c_str());
    } else if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, errorTextColour());
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    } else if (!message_.empty()) {
        ImGui::TextWrapped("%s", message_.c_str());
    }
    recordWindow(rects_, "animate.window");
    ImGui::End();
}

void SlideTools::startRender(const Scene& scene, const fs::path& base_dir, const std::string& source_name) {
    error_.clear();
    AnimationRequest request;
    request.argument = field_ + "=" + from_ + ":" + to_;
    request.frames = frames_;
    request.fps = fps_;
    request.width = width_;
    request.height = height_;
    if (const auto problem = checkAnimationOutput(output_, request.output)) {
        error_ = *problem;
        return;
    }
    try {
        // The job plans its frames from its own copy: later edits of the scene do not reach it.
        job_ = std::make_unique<AnimationJob>(scene, base_dir, source_name, request, scene.srgb_output);
        if (!renderer_) renderer_ = std::make_unique<Renderer>();
    } catch (const std::exception& e) {
        error_ = e.what();
        job_.reset();
    }
}

// ---- recording the viewport ----------------------------------------------------------------------

void SlideTools::toggleRecording() {
    if (recording_) {
        stopRecording();
        return;
    }
    recording_ = true;
    recorded_ = std::make_unique<GifWriter>(kRecordedDelayCs, /*srgb=*/false);  // the pixels are as shown
    recorded_bytes_ = 0;
    recorded_w_ = recorded_h_ = 0;
    last_capture_ = {};
    say("Recording the viewport: choose View > Stop recording to write the GIF");
}

void SlideTools::afterSceneDrawn(const PanePixels& pixels) {
    if (!recording_ || pixels.width <= 0 || pixels.height <= 0) return;
    const Clock::time_point now = Clock::now();
    if (recorded_->frameCount() > 0 && now - last_capture_ < kCaptureInterval) return;
    if (recorded_->frameCount() > 0 && (pixels.width != recorded_w_ || pixels.height != recorded_h_)) {
        stopRecording();  // a GIF keeps one size: the window was resized, so the recording ends here
        return;
    }
    recorded_w_ = pixels.width;
    recorded_h_ = pixels.height;
    last_capture_ = now;
    recorded_->addFrame(readBackBufferRegion(pixels.x, pixels.y_bottom, pixels.width, pixels.height));
    recorded_bytes_ += static_cast<std::size_t>(pixels.width) * pixels.height * 3;
    if (static_cast<int>(recorded_->frameCount()) >= kMaxRecordedFrames || recorded_bytes_ >= kMaxRecordedBytes) {
        stopRecording();
    }
}

void SlideTools::stopRecording() {
    recording_ = false;
    std::unique_ptr<GifWriter> gif = std::move(recorded_);
    if (!gif || gif->frameCount() == 0) {
        say("Recording stopped: no frame was drawn while it ran");
        return;
    }
    const std::size_t count = gif->frameCount();
    try {
        record_path_ = claimNumberedFile(record_folder_.empty() ? fs::path(".") : record_folder_, "recording", ".gif");
        const GifError8 error = gif->finish(record_path_);
        platform_files::fileWritten(record_path_);
        say("wrote " + fs::absolute(record_path_).string() + " (" + std::to_string(count) + " frames, " +
                   std::to_string(recorded_w_) + "x" + std::to_string(recorded_h_) + ", largest palette difference " +
                   std::to_string(error.max_abs) + "/255)");
        std::cout << "shadelab: " << message_ << std::endl;
    } catch (const std::exception& e) {
        say(std::string("Recording not written: ") + e.what());
        std::cerr << "shadelab: " << message_ << "\n";
    }
}

}  // namespace shadelab::app
