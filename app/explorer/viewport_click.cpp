// viewport_click.cpp — clicks on the viewport: a left click selects the object under the cursor
// (explorer_app.h, selection_outline.h), a right click opens the context menu (viewport_menu.h).
// Selection is the explorer's state, like the panel's selected light: it is not a scene edit and
// makes no step in the edit history.
#include "explorer_app.h"

#include "scene_objects.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace shadelab::app {

void ExplorerApp::dragEnded() {
    viewport_.camera.endDrag();
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_.handle(), &x, &y);
    viewport_.click.released(x, y);  // a left press released where it was pressed: selectAt on the next frame
    viewport_.context_click.released(x, y);  // a right one: the context menu on the next frame
}

bool ExplorerApp::sceneSettled() const {
    const bool button_down = glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                             glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                             glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    return !button_down && !ImGui::IsAnyItemActive();
}

void ExplorerApp::selectAt(double x, double y) {
    const ClickPick pick = instruments_.click(x, y, InstrumentContext{scene_, renderer_, resolvedObjects()});
    if (!pick.error.empty()) {
        status_.message = pick.error;
    } else if (!pick.on_scene_pane) {
        return;  // the |A - B| pane: nothing to select there
    } else if (!pick.object || *pick.object >= scene_.objects.size()) {
        // The background keeps the selection: the panel always edits one object.
        const std::size_t kept = clampSelection(scene_, panel_.selected_object);
        status_.message = scene_.objects.empty() ? std::string("Select: the background")
                                                 : "Select: the background; " + scene_.objects[kept].name + " stays selected";
    } else {
        panel_.selected_object = *pick.object;
        status_.message = "Selected " + scene_.objects[*pick.object].name;
    }
    requestFrames(kFramesAfterInput);
}

void ExplorerApp::carryOut(const ViewportMenuChoice& choice) {
    if (choice.select) selectAt(viewport_.menu.at[0], viewport_.menu.at[1]);
    if (choice.model) scene_.model = *choice.model;
    if (choice.command) runCommand(*choice.command);
    if (choice.copy_link) copyLink();
}

}  // namespace shadelab::app
