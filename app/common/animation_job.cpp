// animation_job.cpp — see animation_job.h.
#include "common/animation_job.h"

#include "shadelab/file_writer.h"
#include "shadelab/renderer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace shadelab::app {
namespace {

// One %d or %0Nd (N of 1..9 digits) and no other '%'.
const std::regex& framePattern() {
    static const std::regex pattern(R"(^[^%]*%(0[1-9])?d[^%]*$)");
    return pattern;
}

int delayFor(int fps) {
    if (fps < 1 || fps > 100) throw AnimationError("--fps must be in 1..100");
    return static_cast<int>(std::lround(100.0 / fps));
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

AnimationJob::AnimationJob(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                           const AnimationRequest& request, bool srgb)
    : frames_(planAnimation(base, request.argument, request.frames, base_dir, source_name)),
      request_(request),
      srgb_(srgb),
      gif_(delayFor(request.fps), srgb) {
    checkWritable(request.output.gif ? request.output.path : framePath(request.output.path, 1));
}

void AnimationJob::renderNext(Renderer& renderer) {
    if (allRendered()) return;
    const AnimationFrame& frame = frames_[next_];
    renderer.renderImage({frame.scene, frame.resolved_objs}, request_.width, request_.height, image_);
    if (request_.output.gif) {
        gif_.addFrame(image_);
    } else {
        ImageWriteOptions options;
        options.srgb = srgb_;
        writeImage(image_, framePath(request_.output.path, static_cast<int>(next_) + 1), options);
    }
    ++next_;
}

std::string AnimationJob::finish() {
    std::ostringstream messages;
    if (request_.output.gif) {
        const GifError8 error = gif_.finish(request_.output.path);
        finished_ = true;
        messages << "wrote " << std::filesystem::absolute(request_.output.path).string() << " (" << next_ << " frames at "
                 << request_.fps << " fps, " << request_.width << "x" << request_.height
                 << "; one 256-colour palette: largest difference from the 8-bit frames " << error.max_abs << "/255, RMSE "
                 << error.rmse << "/255)\n";
    } else {
        messages << "wrote " << next_ << " frames, " << std::filesystem::absolute(framePath(request_.output.path, 1)).string()
                 << " to " << framePath(request_.output.path, static_cast<int>(next_)) << "\n";
    }
    messages << frames_.front().label << " ... " << frames_[next_ > 0 ? next_ - 1 : 0].label << "\n";
    return messages.str();
}

std::vector<std::filesystem::path> AnimationJob::writtenFiles() const {
    if (request_.output.gif) return finished_ ? std::vector<std::filesystem::path>{request_.output.path} : std::vector<std::filesystem::path>{};
    std::vector<std::filesystem::path> files;
    for (std::size_t i = 0; i < next_; ++i) files.emplace_back(framePath(request_.output.path, static_cast<int>(i) + 1));
    return files;
}

}  // namespace shadelab::app
