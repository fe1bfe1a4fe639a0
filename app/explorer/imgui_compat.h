// imgui_compat.h — the one home of every difference between the Dear ImGui versions shadelab builds
// against: 1.86 (Debian 12) and 1.90.1 (Debian 13, Ubuntu 24.04). IMGUI_VERSION_NUM is read here and
// nowhere else; the explorer, its instruments and the tests use the spellings below.
//
// What differs:
//   - keys: 1.86 indexes key state by the platform backend's own codes (GLFW's, where letters are their
//     ASCII capitals) and maps the named keys through GetKeyIndex; 1.87 and later name every key with
//     an ImGuiKey value, and 1.90 removed the integer overloads;
//   - input: 1.86 samples the key and mouse state once per frame, and its GLFW backend polls the
//     cursor; 1.87 and later queue input events (io.AddKeyEvent, io.AddMousePosEvent), and their GLFW
//     backend learns the cursor position only from the cursor callback it is handed. The queue hands
//     a fast burst (a key's press and its release, each typed character) to ImGui one change per
//     frame, so a frame loop that idles between events must go on drawing while events wait.
#pragma once

#include <imgui.h>

#if !defined(IMGUI_VERSION_NUM) || IMGUI_VERSION_NUM < 18600
#error "shadelab needs Dear ImGui 1.86 or later"
#endif

// 1 where ImGui queues input events and its GLFW backend has a cursor-position callback (1.87+), 0
// where it samples input once per frame (1.86). For the platform glue's #if; code elsewhere calls the
// functions below.
#if IMGUI_VERSION_NUM >= 18700
#define SHADELAB_IMGUI_INPUT_EVENTS 1
#else
#define SHADELAB_IMGUI_INPUT_EVENTS 0
#endif

#if SHADELAB_IMGUI_INPUT_EVENTS
#include <imgui_internal.h>  // ImGuiContext::InputEventsQueue
#endif

namespace shadelab::app::imgui_compat {

// Whether ImGui sees a press and its release that arrive between two frames (true with the event
// queue; false in 1.86, where the platform glue holds such a release back for a frame).
inline constexpr bool kSeesPressAndReleaseInOneFrame = SHADELAB_IMGUI_INPUT_EVENTS == 1;

// Input events that ImGui has queued and not yet applied (always false in 1.86, which has no queue).
// While true, the explorer draws another frame instead of waiting for the next event.
inline bool inputEventsPending() {
#if SHADELAB_IMGUI_INPUT_EVENTS
    const ImGuiContext* context = ImGui::GetCurrentContext();
    return context != nullptr && !context->InputEventsQueue.empty();
#else
    return false;
#endif
}

// A named key (ImGuiKey_Escape, ImGuiKey_Enter, ImGuiKey_PageDown, ...) went down this frame; with
// `repeat`, also when it auto-repeats while held.
inline bool keyPressed(ImGuiKey key, bool repeat = true) {
#if SHADELAB_IMGUI_INPUT_EVENTS
    return ImGui::IsKeyPressed(key, repeat);
#else
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), repeat);
#endif
}

// The letter key `upper` ('A'..'Z', whatever the keyboard layout types) went down this frame.
inline bool letterPressed(char upper, bool repeat = false) {
    if (upper < 'A' || upper > 'Z') return false;
#if SHADELAB_IMGUI_INPUT_EVENTS
    return ImGui::IsKeyPressed(static_cast<ImGuiKey>(ImGuiKey_A + (upper - 'A')), repeat);
#else
    return ImGui::IsKeyPressed(upper, repeat);  // the GLFW backend's index: GLFW_KEY_A == 'A'
#endif
}

}  // namespace shadelab::app::imgui_compat
