// edit_history.h — undo and redo for the explorer, as snapshots of the Scene value.
//
// Every edit of the explorer (panel, shortcuts, instruments, a camera orbit, an open or a drop) is a
// change of one plain Scene, so the history keeps whole Scenes, not commands: the explorer records
// the scene whenever no gesture is in progress (no widget active, no mouse button held), which makes
// one slider drag or one orbit drag one step, however many frames it took. No ImGui, no GL.
//
// Memory: at most `max_steps` Scenes (kMaxHistorySteps by default). A Scene holds its lights, the
// material and the mesh reference, a few kilobytes for the largest preset the schema allows
// (kMaxLights lights), so the whole history stays under a few megabytes. When full, the oldest step
// goes.
#pragma once

#include "shadelab/scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace shadelab::app {

inline constexpr std::size_t kMaxHistorySteps = 256;

struct HistoryStep {
    Scene scene;
    std::string label;  // what led to it: "material.shininess 51.2 → 102.4", "open gold-sphere.json"
};

class EditHistory {
public:
    explicit EditHistory(const Scene& initial, std::size_t max_steps = kMaxHistorySteps);

    // Starts over with one step (a new document that asks for no undo of its own).
    void reset(const Scene& scene, std::string label = "start");
    // Records `scene` as a new step after the current one when it differs from it, dropping the steps
    // that redo would have reached. `label` empty: describeChange of the two scenes. Returns whether a
    // step was added.
    bool record(const Scene& scene, std::string label = {});

    bool canUndo() const { return current_ > 0; }
    bool canRedo() const { return current_ + 1 < steps_.size(); }
    // Moves one step back (forward) and returns the scene to show. Call only when canUndo (canRedo).
    const Scene& undo();
    const Scene& redo();
    // Moves to any step (the Edit menu's history list); `index` < steps().size().
    const Scene& jumpTo(std::size_t index);

    // "Undo material.shininess 51.2 → 102.4" / "Redo ..."; "Undo" / "Redo" when there is nothing.
    std::string undoLabel() const;
    std::string redoLabel() const;
    const std::vector<HistoryStep>& steps() const { return steps_; }
    std::size_t current() const { return current_; }
    const Scene& currentScene() const { return steps_[current_].scene; }

private:
    std::size_t max_steps_;
    std::vector<HistoryStep> steps_;
    std::size_t current_ = 0;
};

// What changed from `before` to `after`, in preset field paths: "material.shininess 51.2 → 102.4" for
// one value, "lights[0].position [2, 2, 2] → [0, 2, 2.8]" for a vector, "camera (3 values)" when
// several values under one field changed, "4 changes" otherwise; "no change" for equal scenes.
std::string describeChange(const Scene& before, const Scene& after);

}  // namespace shadelab::app
