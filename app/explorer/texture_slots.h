// texture_slots.h — the panel's texture slots for the selected object's material: for the diffuse map
// and the specular map each a thumbnail, the file name, Open... (a path field and the image files of
// the document's folder, as the Open preset dialog offers presets) and Clear, and the map's options:
// filter, wrap, uv_scale and uv_offset.
//
// Contract:
//  * Every change is an edit of the Scene value in place, as the rest of the panel makes them, so the
//    explorer's undo history records it (one step per change; Ctrl+Z undoes it). The edits themselves
//    and their checks are texture_slot_edits.h: a file that cannot be read, or a map on a mesh without
//    texture coordinates, is refused with the loader's message (field, file, reason) shown under the
//    slot, and nothing changes. With "same material for all objects" on, every object's mesh must
//    have texture coordinates, since the map reaches them all.
//  * Thumbnails are the map's file decoded as the renderer decodes it, box-filtered down to at most
//    64 texels a side, shown as the file looks (a colour map re-encoded to sRGB, a data map as its
//    levels). They are GL textures (ImGuiTexture): the panel's one GL work, done while the explorer's
//    context is current, as every panel call is. A thumbnail is read once per file and kept.
//  * Call between ImGui::NewFrame() and ImGui::Render(), inside the panel's window.
#pragma once

#include "panel.h"

#include "shadelab/mesh_fit.h"
#include "shadelab/scene.h"

namespace shadelab::app {

// The slots of scene.objects[state.selected_object]'s material. `resolved`: the document's OBJ files
// and its folder, against which map files are resolved (ResolvedObjs::texture_dir).
// `default_filter`: the renderer's filter for a map that names none (Renderer::defaultFilter).
void textureSlotsSection(Scene& scene, PanelState& state, const ResolvedObjs& resolved, Filter default_filter,
                         float ui_scale);

}  // namespace shadelab::app
