// objects_section.h — the panel's Objects section: the scene's objects as a list (a click selects the
// object the rest of the panel edits), add a shape or an OBJ file, duplicate, delete, rename, reorder,
// "same material for all", and the Frame selection / Frame scene buttons. Every edit is a change of
// the Scene value (scene_objects.h).
#pragma once

#include "panel.h"

namespace shadelab::app {

// `resolved.not_loaded`: objects whose model did not load, flagged in the list.
void objectsSection(Scene& scene, PanelState& state, const ResolvedObjs& resolved, PanelRequests& requests);

}  // namespace shadelab::app
