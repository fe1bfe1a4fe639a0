// A link reproduces its scene (gl tier): every example rendered from its file and from its link, in
// process and through shadelab-render (the link as its preset argument, and `--link`), gives the same
// pixels, byte for byte.
#include "gl_test.h"
#include "example_presets.h"
#include "render_command.h"
#include "file_text.h"
#include "shadelab/link_loader.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"
#include "shadelab/scene_link.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = SHADELAB_EXAMPLES_DIR;

using GlSceneLink = GlTest;

TEST_F(GlSceneLink, EveryExampleRendersTheSameFromItsLink) {
    Renderer renderer;
    const std::vector<fs::path> presets = testing::examplePresets(kExamples);
    ASSERT_GE(presets.size(), 40u);
    for (const fs::path& preset : presets) {
        SCOPED_TRACE(preset.string());
        const LoadedPreset loaded = loadPreset(preset);
        const SceneLink made = makeSceneLink(loaded.scene, loaded.resolved(), kExamples, kDefaultWebUrl);
        ASSERT_FALSE(made.url.empty());
        const LoadedLink link = loadLink(made.url, kExamples);
        const Image from_file = renderer.renderImage({loaded.scene, loaded.resolved()}, 96, 72);
        const Image from_link = renderer.renderImage({link.scene, link.files}, 96, 72);
        ASSERT_EQ(from_file.pixels.size(), from_link.pixels.size());
        EXPECT_TRUE(from_file.pixels == from_link.pixels);
    }
}

TEST_F(GlSceneLink, ShadelabRenderTakesALinkAsItsPreset) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-link-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const char* name : {"crate.json", "spot-floor-objects.json", "lecture/03-plus-specular.json"}) {
        SCOPED_TRACE(name);
        const fs::path preset = kExamples / name;
        const auto printed = testing::runRenderer({preset.string(), "--link"}, dir / "link.txt");
        ASSERT_EQ(printed.exit_code, 0) << printed.output;
        std::string url = printed.output;
        while (!url.empty() && url.back() == '\n') url.pop_back();
        ASSERT_EQ(url.rfind(std::string(kDefaultWebUrl), 0), 0u) << url;
        const auto file = testing::runRenderer({preset.string(), "--size", "64x48", "-o", (dir / "file.png").string()},
                                               dir / "file.log");
        const auto link = testing::runRenderer({url, "--size", "64x48", "-o", (dir / "link.png").string()}, dir / "link.log");
        const auto fragment = testing::runRenderer({url.substr(url.find('#')), "--size", "64x48", "-o",
                                                    (dir / "fragment.png").string()},
                                                   dir / "fragment.log");
        ASSERT_EQ(file.exit_code, 0) << file.output;
        ASSERT_EQ(link.exit_code, 0) << link.output;
        ASSERT_EQ(fragment.exit_code, 0) << fragment.output;
        const std::string png = testing::readFileText(dir / "file.png");
        EXPECT_EQ(testing::readFileText(dir / "link.png"), png);
        EXPECT_EQ(testing::readFileText(dir / "fragment.png"), png);
    }
    const auto refused = testing::runRenderer({"#scene=j+AA", "-o", (dir / "bad.png").string()}, dir / "bad.log");
    EXPECT_EQ(refused.exit_code, 1);
    EXPECT_NE(refused.output.find("belongs to standard base64"), std::string::npos) << refused.output;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab
