// render_animation.h — `shadelab-render --animate FIELD=FROM:TO --frames N -o OUT.gif` (or
// `-o OUT-%03d.png`): every frame of an AnimationJob in a row, with a progress line on stderr.
#pragma once

#include "common/animation_job.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <ostream>
#include <string>

namespace shadelab::app {

// Plans and renders every frame on the current GL context and writes them; prints what it wrote (and,
// for a GIF, the palette's error against the 8-bit frames) to `messages`, progress to stderr.
// Throws AnimationError for a bad animation (a usage error), anything else for a failure.
void renderAnimation(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                     const AnimationRequest& request, bool srgb, std::ostream& messages);

}  // namespace shadelab::app
