// render_animation.cpp — see render_animation.h.
#include "render_animation.h"

#include "progress_line.h"
#include "shadelab/animation.h"
#include "shadelab/file_writer.h"
#include "shadelab/gif_writer.h"
#include "shadelab/image.h"
#include "shadelab/renderer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>

namespace shadelab::app {
namespace {

// One %d or %0Nd (N of 1..9 digits) and no other '%'.
const std::regex& framePattern() {
    static const std::regex pattern(R"(^[^%]*%(0[1-9])?d[^%]*$)");
    return pattern;
}

}  // namespace

std::optional<std::string> checkAnimationOutput(const std::string& path, AnimationOutput& out) {
    out.path = path;
    const std::filesystem::path as_path(path);
    if (isStdoutPath(as_path)) return "--animate writes a file: a .gif or numbered images such as frame-%03d.png";
    std::string extension = as_path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".gif") {
        if (path.find('%') != std::string::npos) return "-o " + path + ": a GIF holds every frame; leave out the %d";
        out.gif = true;
        return std::nullopt;
    }
    if (!std::regex_match(as_path.filename().string(), framePattern())) {
        return "-o " + path + ": --animate writes a .gif, or numbered images named with one %d or %03d "
                              "(e.g. frame-%03d.png)";
    }
    try {
        imageFormatForPath(framePath(path, 1));
    } catch (const ImageError& error) {
        return error.what();
    }
    return std::nullopt;
}

std::string framePath(const std::string& pattern, int number) {
    char buffer[4096];
    const int length = std::snprintf(buffer, sizeof buffer, pattern.c_str(), number);
    if (length < 0 || length >= static_cast<int>(sizeof buffer)) throw std::length_error("frame path too long");
    return buffer;
}

void renderAnimation(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                     const AnimationRequest& request, bool srgb, std::ostream& messages) {
    const std::vector<AnimationFrame> frames =
        planAnimation(base, request.argument, request.frames, base_dir, source_name);
    if (request.fps < 1 || request.fps > 100) throw AnimationError("--fps must be in 1..100");
    checkWritable(request.output.gif ? request.output.path : framePath(request.output.path, 1));

    Renderer renderer;
    Image image;  // reused: renderImage allocates nothing once it has the size
    GifWriter gif(static_cast<int>(std::lround(100.0 / request.fps)), srgb);
    ProgressLine progress("frame", static_cast<int>(frames.size()));
    ImageWriteOptions options;
    options.srgb = srgb;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        renderer.renderImage(frames[i].scene, request.width, request.height, image, frames[i].resolved_objs);
        if (request.output.gif) {
            gif.addFrame(image);
        } else {
            const std::string path = framePath(request.output.path, static_cast<int>(i) + 1);
            writeImage(image, path, options);
        }
        progress.step();
    }
    if (request.output.gif) {
        const GifError8 error = gif.finish(request.output.path);
        messages << "wrote " << std::filesystem::absolute(request.output.path).string() << " (" << frames.size()
                 << " frames at " << request.fps << " fps, " << request.width << "x" << request.height
                 << "; one 256-colour palette: largest difference from the 8-bit frames " << error.max_abs
                 << "/255, RMSE " << error.rmse << "/255)\n";
    } else {
        messages << "wrote " << frames.size() << " frames, " << std::filesystem::absolute(framePath(request.output.path, 1)).string()
                 << " to " << framePath(request.output.path, static_cast<int>(frames.size())) << "\n";
    }
    messages << frames.front().label << " ... " << frames.back().label << "\n";
}

}  // namespace shadelab::app
