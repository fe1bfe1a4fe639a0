// challenge.h — challenge mode: match a target image made with hidden parameters.
//
// A challenge is an ordinary preset (the target) plus a task text and the list of fields that are
// hidden from the student. The student starts from the target with those fields reset to shadelab's
// defaults, moves the sliders, and is scored by how close the render comes to the target's render.
// The built-in challenges are listed in examples/challenges/challenges.json:
//   { "shadelab_challenges": 1,
//     "challenges": [ { "file": "gold.json", "task": "Match the gold ...", "hidden": ["material"] } ] }
// "file" is relative to the index's folder (or absolute); "hidden" is optional and defaults to
// ["material"]. A preset on its own is also a challenge (loadChallengePreset), with hidden = ["material"].
//
// Hideable fields (hideableFields()): "material", "material.ambient", "material.diffuse",
// "material.specular", "material.shininess", "model", "shading", "ambient_light", and per light
// "lights[i].color", "lights[i].position", "lights[i].direction", "lights[i].attenuation". A hidden
// field starts at the default of its type in scene.h (Material{}, Light{}, Scene{}).
//
// Score (challengeScore): 100 · (1 − RMSE(target, attempt) / RMSE(target, black)), clamped to
// [0, 100], with the RMSE over every pixel and the RGB channels (alpha ignored), in linear float.
// So an exact match scores 100, a black attempt (or any attempt as far off as black) scores 0, and an
// attempt that is uniformly 10% too bright scores 90. When the target itself is black everywhere,
// the score is 100 for a black attempt and 0 for anything else. An attempt with a NaN or infinite
// channel scores 0 (the GPU produced no usable image); a target with one, or images of different
// sizes, throws std::invalid_argument naming the problem.
#pragma once

#include "shadelab/image.h"
#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

inline constexpr int kChallengeSchemaVersion = 1;

class ChallengeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ChallengeScore {
    double score = 0.0;          // the documented score in [0, 100]
    double rmse = 0.0;           // RMSE(target, attempt)
    double rmse_of_black = 0.0;  // RMSE(target, black) = the root mean square of the target
};

ChallengeScore scoreChallenge(const Image& target, const Image& attempt);
double challengeScore(const Image& target, const Image& attempt);  // scoreChallenge(...).score

struct Challenge {
    std::string file;                    // as written in the index
    std::filesystem::path preset;        // absolute
    std::string title;                   // the target preset's name
    std::string task;                    // what the student is asked to do
    std::vector<std::string> hidden;     // hidden fields, validated against the target
    Scene target;
    ResolvedObjs resolved;  // the target's files (LoadedPreset::resolved()): each OBJ, the texture folder
};

// The fields "hidden" may name (the per-light ones with "[i]").
const std::vector<std::string>& hideableFields();

// The scene the student starts from: `target` with each hidden field reset to its default. Throws
// ChallengeError naming the entry for an unknown field or a light index the target does not have,
// e.g. "hidden[1]: lights[3].color: the target has 2 lights".
Scene challengeStart(const Scene& target, const std::vector<std::string>& hidden);

// What the student is shown about the hidden fields once they give up: "material.shininess = 51.2", ...
std::vector<std::string> revealHidden(const Scene& target, const std::vector<std::string>& hidden);

// The scene the attempt is scored with: `attempt`'s lighting (material, model, shading, ambient light,
// lights, options) seen exactly as the target is seen (the target's camera, mesh, transform and
// background), so orbiting the camera or changing the mesh neither helps nor hurts the score.
Scene scoredAttempt(const Scene& attempt, const Scene& target);

// Reads a challenge index (see above). Every target must load (loadPreset) and every hidden list must
// be valid, else ChallengeError "<index>: challenges[2].hidden[0]: unknown field \"colour\"; hideable: ...".
std::vector<Challenge> loadChallenges(const std::filesystem::path& index_path);
// One preset as a challenge (task "Match the target image.", hidden ["material"]).
Challenge loadChallengePreset(const std::filesystem::path& preset_path);

}  // namespace shadelab
