// render_animation.cpp — see render_animation.h.
#include "render_animation.h"

#include "progress_line.h"
#include "shadelab/renderer.h"

namespace shadelab::app {

void renderAnimation(const Scene& base, const std::filesystem::path& base_dir, const std::string& source_name,
                     const AnimationRequest& request, bool srgb, std::ostream& messages) {
    AnimationJob job(base, base_dir, source_name, request, srgb);
    Renderer renderer;
    ProgressLine progress("frame", job.frameCount());
    while (!job.allRendered()) {
        job.renderNext(renderer);
        progress.step();
    }
    messages << job.finish();
}

}  // namespace shadelab::app
