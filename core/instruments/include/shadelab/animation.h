// animation.h — a preset field moving from one value to another over N frames, for slides
// (`shadelab-render PRESET.json --animate material.shininess=5:500 --frames 60 -o shininess.gif`).
//
// Contract:
//  * An animation is "FIELD=FROM:TO". FIELD is a preset field path as --sweep takes it
//    ("material.shininess", "lights[0].color", "camera.fov_y_deg"); FROM and TO are JSON numbers, or
//    arrays of numbers of the same length, interpolated linearly element by element. The ':' that
//    splits them is the one outside brackets.
//  * Two motions are not preset fields:
//      lights[N].orbit=A0:A1   light N turns about the vertical (+y) axis through the camera's target
//                              by A0..A1 degrees from where the preset puts it (a point or spot light's
//                              position, a spot's direction with it; a directional light's direction);
//      camera.orbit=A0:A1      the camera's eye turns the same way about its target.
//    A positive angle turns counter-clockwise seen from above (+x towards -z).
//  * Frame i of N takes t = i / (N - 1), so the first frame is FROM and the last TO. An orbit whose
//    span is a whole number of turns (0:360) takes t = i / N instead, so that the GIF loops without
//    showing the same picture twice.
//  * Every frame's scene is written into the preset's JSON and validated by parsePreset, as a sweep's
//    cells are (contact_sheet.h): a value the preset refuses is refused with the preset's message.
//  * Throws AnimationError naming the argument for a malformed one, FROM and TO of different shapes,
//    a non-numeric value, a light index past the scene's lights, or frames outside 1..kMaxAnimationFrames.
#pragma once

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

inline constexpr int kMaxAnimationFrames = 1000;

class AnimationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct AnimationFrame {
    Scene scene;
    ResolvedObjs resolved_objs;          // LoadedPreset::resolved(): each object's OBJ, the texture folder
    std::string label;                   // "material.shininess = 27.5", "lights[0].orbit = 90°"
};

// The scenes of every frame, in order. `base_dir` resolves a relative OBJ path (the preset's folder);
// `source_name` prefixes parsePreset's messages.
std::vector<AnimationFrame> planAnimation(const Scene& base, const std::string& argument, int frames,
                                          const std::filesystem::path& base_dir, const std::string& source_name);

}  // namespace shadelab
