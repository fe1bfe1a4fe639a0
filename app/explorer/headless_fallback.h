// headless_fallback.h — what `shadelab` does where no window can be opened: it says so in one line and
// renders the preset with the sibling `shadelab-render` executable (EGL or OSMesa) instead.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab::app {

struct HeadlessRequest {
    std::filesystem::path preset;      // empty: render the built-in default scene
    std::filesystem::path output;      // the PNG to write
    std::optional<std::string> size;   // "WxH", passed on to shadelab-render
    std::optional<std::string> backend;  // egl|osmesa|auto, passed on as --backend
};

// `shadelab-render` in the folder of the running executable (/proc/self/exe).
std::filesystem::path siblingRenderer();

// Runs shadelab-render on the request (writing the default scene to a temporary preset first when no
// preset is given), waits for it and returns its exit status. shadelab-render prints where the PNG
// went; a renderer that cannot be started is reported here, with a non-zero status.
int renderHeadless(const HeadlessRequest& request);

}  // namespace shadelab::app
