// lecture.h — lecture mode: a sequence of ordinary presets, each with a caption, walked through with
// next and previous. The built-in sequence is examples/lecture/lecture.json; docs/instruments.md
// describes how a teacher writes another.
//
// The index file (schema "shadelab_lecture": 1):
//   { "shadelab_lecture": 1,
//     "title": "Lecture 05: Lighting and shading",
//     "steps": [ { "file": "01-ambient-only.json", "caption": "Ambient only: I_a k_a ..." }, ... ] }
// "file" is relative to the index's folder (or absolute) and must be a preset that loadPreset accepts;
// "caption" is the text shown for the step (non-empty). A step's title is its preset's "name".
//
// Contract:
//  * LectureSequence::load validates the index and loads every step's preset up front, so a broken
//    step is reported when the lecture opens, not in the middle of it. Errors throw LectureError with
//    "<source>: <field path>: <what is wrong>", e.g. "lecture.json: steps[3].file: file not found:
//    /…/04-phong.json", or the preset's own message after "steps[3].file: ". Unknown keys become
//    warnings ("steps[0].note: unknown key (ignored)"). Never a crash.
//  * Navigation CLAMPS, it does not wrap: next() on the last step and previous() on the first stay
//    where they are and return false (a projector remote pressed once too often must not jump back to
//    the start). goTo(i) throws std::out_of_range for i >= size().
#pragma once

#include "shadelab/preset.h"
#include "shadelab/scene.h"

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

inline constexpr int kLectureSchemaVersion = 1;

class LectureError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LectureStep {
    std::string file;              // as written in the index
    std::filesystem::path preset;  // the preset file, absolute
    std::string title;             // the preset's name
    std::string caption;
    Scene scene;                         // the preset, loaded
    ResolvedObjs resolved;  // the step's files (LoadedPreset::resolved()): each OBJ, the texture folder
};

class LectureSequence {
public:
    // Reads and validates an index file (see above). Throws LectureError.
    static LectureSequence load(const std::filesystem::path& index_path);
    // The same from JSON text; `base_dir` resolves relative "file" paths, `source_name` prefixes messages.
    static LectureSequence parse(const std::string& json_text, const std::filesystem::path& base_dir,
                                 const std::string& source_name = "lecture");

    const std::string& title() const { return title_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    std::size_t size() const { return steps_.size(); }  // >= 1 for every loaded sequence
    std::size_t index() const { return index_; }        // 0-based
    const LectureStep& current() const { return steps_[index_]; }
    const LectureStep& step(std::size_t i) const { return steps_.at(i); }
    bool atFirst() const { return index_ == 0; }
    bool atLast() const { return index_ + 1 == steps_.size(); }

    bool next();      // false (and no move) on the last step
    bool previous();  // false (and no move) on the first step
    void goTo(std::size_t i);

private:
    std::string title_;
    std::vector<LectureStep> steps_;
    std::vector<std::string> warnings_;
    std::size_t index_ = 0;
};

}  // namespace shadelab
