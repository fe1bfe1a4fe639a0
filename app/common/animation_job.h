// animation_job.h — the frames of an animation (animation.h) rendered and written one at a time, as
// one animated GIF (gif_writer.h) or as numbered images: shared by `shadelab-render --animate` (all
// frames in a row, with a progress line) and the explorer's "Animate this field" window (a few frames
// per UI frame, with a progress bar).
#pragma once

#include "shadelab/animation.h"
#include "shadelab/gif_writer.h"
#include "shadelab/image.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {
class Renderer;
}

namespace shadelab::app {

// Where an animation goes: a GIF, or a printf-style pattern with one %d (or %0Nd) that numbers the
// frames from 1 in any image format (imageFormatForPath).
struct AnimationOutput {
    std::string path;
    bool gif = false;
};

// Checks `path` as an animation output, before any work. Returns the error to show when it is neither
// a .gif nor a pattern with exactly one %d / %0Nd and a supported extension.
std::optional<std::string> checkAnimationOutput(const std::string& path, AnimationOutput& out);

// The path of frame `number` (from 1) of a numbered pattern.
std::string framePath(const std::string& pattern, int number);

struct AnimationRequest {
    std::string argument;  // FIELD=FROM:TO
    int frames = 30;
    int fps = 25;          // a GIF's frame rate, 1..100
    int width = 800;       // pixels
    int height = 600;
    AnimationOutput output;
};

class AnimationJob {
public:
    // Plans every frame (planAnimation; `base` is copied, never edited) and checks that the output can
    // be written. Throws AnimationError for a bad animation or frame rate, WriteError for an output
    // that cannot be written.
    AnimationJob(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                 const AnimationRequest& request, bool srgb);

    int frameCount() const { return static_cast<int>(frames_.size()); }
    int framesDone() const { return static_cast<int>(next_); }
    bool allRendered() const { return next_ == frames_.size(); }
    // Renders the next frame with `renderer` (on the current GL context) and writes it (numbered
    // images) or keeps it for the GIF. Throws as Renderer::renderImage and writeImage.
    void renderNext(Renderer& renderer);
    // After every frame: writes the GIF. Returns what was written, in a line or two ("wrote ... (30
    // frames at 25 fps, 800x600; one 256-colour palette: ...)", then the first and last frame's label).
    std::string finish();
    // The files the job has written so far: the GIF once finish() wrote it, else the numbered images.
    std::vector<std::filesystem::path> writtenFiles() const;

private:
    std::vector<AnimationFrame> frames_;
    AnimationRequest request_;
    bool finished_ = false;  // finish() wrote the GIF
    bool srgb_;
    std::size_t next_ = 0;
    Image image_;  // reused: renderImage allocates nothing once it has the size
    GifWriter gif_;
};

}  // namespace shadelab::app
