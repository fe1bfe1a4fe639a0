// render_animation.h — `shadelab-render --animate FIELD=FROM:TO --frames N -o OUT.gif` (or
// `-o OUT-%03d.png`): the frames of an animation (animation.h), written as one animated GIF or as
// numbered images.
#pragma once

#include "shadelab/scene.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace shadelab::app {

// Where an animation goes: a GIF, or a printf-style pattern with one %d (or %0Nd) that numbers the
// frames from 1 in any image format (render_main's extensions).
struct AnimationOutput {
    std::string path;
    bool gif = false;
};

// Checks `path` as an animation output, before any work. Returns the error to print (a usage error)
// when it is neither a .gif nor a pattern with exactly one %d / %0Nd and a supported extension.
std::optional<std::string> checkAnimationOutput(const std::string& path, AnimationOutput& out);

// The path of frame `number` (from 1) of a numbered pattern.
std::string framePath(const std::string& pattern, int number);

struct AnimationRequest {
    std::string argument;  // FIELD=FROM:TO
    int frames = 30;
    int fps = 25;
    int width = 800;
    int height = 600;
    AnimationOutput output;
};

// Plans and renders every frame on the current GL context and writes them; prints what it wrote (and,
// for a GIF, the palette's error against the 8-bit frames) to `messages`, progress to stderr.
// Throws AnimationError for a bad animation (a usage error), anything else for a failure.
void renderAnimation(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                     const AnimationRequest& request, bool srgb, std::ostream& messages);

}  // namespace shadelab::app
