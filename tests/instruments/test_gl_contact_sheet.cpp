// Contact sheets on the headless backend (gl tier): every cell of a sheet is compared pixel for pixel
// with a single render of the same combination, made from a scene the test builds itself (not through
// the sweep code), both in-process and through the shadelab-render command line.
#include "shadelab/contact_sheet.h"
#include "shadelab/image.h"
#include "gl_test.h"
#include "image_compare.h"
#include "render_command.h"
#include "shadelab/preset.h"
#include "shadelab/renderer.h"
#include "shadelab/font_lookup.h"
#include "shadelab/text_raster.h"

#include <glm/common.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace shadelab {

using testing::CommandResult;
using testing::largestDifference;
using testing::runRenderer;

namespace {

namespace fs = std::filesystem;

fs::path examplesDir() { return fs::path(SHADELAB_EXAMPLES_DIR); }

// The pixels of `rect` in `sheet` as an image of their own.
Image crop(const Image& sheet, const PixelRect& rect) {
    Image out;
    out.width = rect.width;
    out.height = rect.height;
    for (int y = 0; y < rect.height; ++y) {
        for (int x = 0; x < rect.width; ++x) out.pixels.push_back(sheet.at(rect.x + x, rect.y + y));
    }
    return out;
}

// What an 8-bit linear PNG can hold of `image`: every channel clamped to [0, 1].
Image clamped(Image image) {
    for (glm::vec4& pixel : image.pixels) pixel = glm::clamp(pixel, glm::vec4(0.0f), glm::vec4(1.0f));
    return image;
}

class GlContactSheet : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        work_dir_ = fs::temp_directory_path() /
                    ("shadelab-contact-sheet-" + std::to_string(::getpid()) + "-" +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(work_dir_);
        fs::create_directories(work_dir_);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(work_dir_);
        GlTest::TearDown();
    }

    // A single render the way `shadelab-render PRESET -o OUT` makes one: a renderer of its own.
    static Image singleRender(const Scene& scene, int width, int height, const fs::path& resolved_obj = {}) {
        Renderer renderer;
        return renderer.renderImage({scene, resolved_obj}, width, height);
    }

    static ContactSheetPlan plan(const Scene& base, const std::vector<std::string>& arguments, const fs::path& base_dir) {
        std::vector<Sweep> sweeps;
        for (const std::string& argument : arguments) sweeps.push_back(parseSweep(argument));
        return planContactSheet(base, sweeps, base_dir, "test preset");
    }

    // Renders the sheet with ONE renderer for every cell, as shadelab-render does.
    static Image sheetOf(const ContactSheetPlan& plan, const ContactSheetLayout& layout, const Font& font) {
        Renderer renderer;
        return renderContactSheet(plan, layout, font, [&](const ContactSheetCell& cell, int width, int height) {
            return renderer.renderImage({cell.scene, cell.resolved_objs}, width, height);
        });
    }

    fs::path work_dir_;
};

TEST_F(GlContactSheet, EachCellEqualsASingleRenderOfItsCombination) {
    const LoadedPreset gold = loadPreset(examplesDir() / "gold-sphere.json");
    const Font font = Font::loadDefault();
    const ContactSheetPlan sheet_plan =
        plan(gold.scene, {"material.shininess=5,150", "model=phong,blinn-phong"}, examplesDir());
    const ContactSheetLayout layout = layoutContactSheet(sheet_plan, 96, 72, font);
    const Image sheet = sheetOf(sheet_plan, layout, font);

    const double shininess[] = {5.0, 150.0};
    const LightingModel models[] = {LightingModel::Phong, LightingModel::BlinnPhong};
    std::vector<Image> cells;
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 2; ++column) {
            Scene expected = gold.scene;
            expected.objects[0].material.shininess = shininess[row];
            expected.model = models[column];
            const Image single = singleRender(expected, 96, 72);
            const Image cell = crop(sheet, layout.cells[static_cast<std::size_t>(row * 2 + column)]);
            EXPECT_EQ(largestDifference(cell, single), 0.0f) << "cell row " << row << ", column " << column;
            cells.push_back(cell);
        }
    }
    // The swept values matter: no two cells are alike, so a sheet of one repeated render cannot pass.
    for (std::size_t a = 0; a < cells.size(); ++a) {
        for (std::size_t b = a + 1; b < cells.size(); ++b) EXPECT_GT(largestDifference(cells[a], cells[b]), 0.01f) << a << ", " << b;
    }
}

TEST_F(GlContactSheet, CellsThatChangeProgramsAndMeshesStillMatchSingleRenders) {
    // One renderer draws every cell: shading changes the program variant and detail rebuilds the mesh
    // between neighbouring cells, so any state left over from the previous cell would show.
    const LoadedPreset coarse = loadPreset(examplesDir() / "coarse-sphere-phong.json");
    const Font font = Font::loadDefault();
    const ContactSheetPlan sheet_plan =
        plan(coarse.scene, {"shading=flat,gouraud,phong", "mesh.detail=6,24", "lights[0].color=[1,1,1],[1,0.3,0.2]"},
             examplesDir());
    ASSERT_EQ(sheet_plan.rows, 6);
    ASSERT_EQ(sheet_plan.columns, 2);
    const ContactSheetLayout layout = layoutContactSheet(sheet_plan, 64, 48, font);
    const Image sheet = sheetOf(sheet_plan, layout, font);

    const ShadingModel shadings[] = {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong};
    const int details[] = {6, 24};
    const Vec3 colours[] = {Vec3{1, 1, 1}, Vec3{1, 0.3, 0.2}};
    for (int row = 0; row < 6; ++row) {
        for (int column = 0; column < 2; ++column) {
            Scene expected = coarse.scene;
            expected.shading = shadings[row / 2];
            expected.objects[0].mesh.detail = details[row % 2];
            expected.lights[0].color = colours[column];
            const Image cell = crop(sheet, layout.cells[static_cast<std::size_t>(row * 2 + column)]);
            EXPECT_EQ(largestDifference(cell, singleRender(expected, 64, 48)), 0.0f) << "row " << row << ", column " << column;
        }
    }
}

TEST_F(GlContactSheet, TheCommandLineSheetMatchesSingleRendersCellByCell) {
    const fs::path preset = examplesDir() / "gold-sphere.json";
    const fs::path png = work_dir_ / "sheet.png", pfm = work_dir_ / "sheet.pfm";
    const CommandResult result =
        runRenderer({preset.string(), "--sweep", "material.shininess=5,150", "--sweep", "model=phong,blinn-phong",
                     "--size", "96x72", "-o", png.string(), "--raw", pfm.string()}, work_dir_ / "command-output.txt");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("contact sheet: 2 row(s) x 2 column(s)"), std::string::npos) << result.output;

    // The layout is a pure function of the plan, the font and the cell size, so it can be recomputed.
    const LoadedPreset gold = loadPreset(preset);
    const Font font = Font::loadDefault();
    const ContactSheetPlan sheet_plan =
        plan(gold.scene, {"material.shininess=5,150", "model=phong,blinn-phong"}, examplesDir());
    const ContactSheetLayout layout = layoutContactSheet(sheet_plan, 96, 72, font);
    const Image raw = readPfm(pfm);  // readPfm restores top-row-first order
    ASSERT_EQ(raw.width, layout.width);
    ASSERT_EQ(raw.height, layout.height);
    const Image png_image = readPng(png);
    ASSERT_EQ(png_image.width, layout.width);
    ASSERT_EQ(png_image.height, layout.height);

    const double shininess[] = {5.0, 150.0};
    const LightingModel models[] = {LightingModel::Phong, LightingModel::BlinnPhong};
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 2; ++column) {
            Scene expected = gold.scene;
            expected.objects[0].material.shininess = shininess[row];
            expected.model = models[column];
            const Image single = singleRender(expected, 96, 72);
            const PixelRect& rect = layout.cells[static_cast<std::size_t>(row * 2 + column)];
            EXPECT_EQ(largestDifference(crop(raw, rect), single, 3), 0.0f) << "PFM cell " << row << ", " << column;
            // The PNG holds the same values, clamped and rounded to 8 bits (linear, no curve).
            EXPECT_LE(largestDifference(crop(png_image, rect), clamped(single), 3), 0.5f / 255.0f + 1e-6f)
                << "PNG cell " << row << ", " << column;
        }
    }
}

TEST_F(GlContactSheet, TheCommandLineUsesCellsOf320x240WithoutSize) {
    const fs::path pfm = work_dir_ / "sheet.pfm";
    const CommandResult result =
        runRenderer({"--sweep", "model=phong,blinn-phong", "-o", (work_dir_ / "sheet.png").string(), "--raw", pfm.string()}, work_dir_ / "command-output.txt");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const Font font = Font::loadDefault();
    const ContactSheetLayout layout =
        layoutContactSheet(plan(defaultScene(), {"model=phong,blinn-phong"}, {}), 320, 240, font);
    const Image raw = readPfm(pfm);
    ASSERT_EQ(raw.width, layout.width);
    ASSERT_EQ(raw.height, layout.height);
    Scene expected = defaultScene();
    expected.model = LightingModel::Phong;
    EXPECT_EQ(largestDifference(crop(raw, layout.cells[0]), singleRender(expected, 320, 240), 3), 0.0f);
}

TEST_F(GlContactSheet, TheSingleRenderOptionsStillWork) {
    const fs::path preset = examplesDir() / "coarse-sphere-phong.json";
    const fs::path pfm = work_dir_ / "single.pfm";
    const CommandResult result = runRenderer({preset.string(), "-o", (work_dir_ / "single.png").string(), "--size",
                                              "80x60", "--shading", "gouraud", "--model", "blinn-phong", "--raw",
                                              pfm.string()}, work_dir_ / "command-output.txt");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    Scene expected = loadPreset(preset).scene;
    expected.shading = ShadingModel::Gouraud;
    expected.model = LightingModel::BlinnPhong;
    EXPECT_EQ(largestDifference(readPfm(pfm), singleRender(expected, 80, 60), 3), 0.0f);
    EXPECT_TRUE(fs::exists(work_dir_ / "single.png"));
}

TEST_F(GlContactSheet, TheCommandLineRefusesBadSweepsWithoutWritingAnything) {
    const std::string preset = (examplesDir() / "gold-sphere.json").string();
    const std::string out = (work_dir_ / "refused.png").string();
    struct Case {
        std::vector<std::string> arguments;
        int exit_code;
        std::vector<std::string> expected;
    };
    std::string many = "1";
    for (int i = 2; i <= 17; ++i) many += "," + std::to_string(i);
    const Case cases[] = {
        {{"--sweep", "material.shinyness=5,10"}, 2, {"--sweep material.shinyness=5,10", "did you mean \"shininess\""}},
        {{"--sweep", "material.shininess=5,-1"}, 2, {"value -1", "material.shininess: must be ≥ 0, got -1"}},
        {{"--sweep", "model=phong,blin"}, 2, {"value blin", "model: expected \"phong\", \"blinn-phong\"", ", got \"blin\""}},
        {{"--sweep", "lights[9].color=[1,0,0]"}, 2, {"lights[9]: no such element"}},
        {{"--sweep", "material.shininess=" + many, "--sweep", "camera.fov_deg=" + many}, 2, {"over the limit of 256"}},
        {{"--sweep", "model=phong", "--model", "phong"}, 2, {"--sweep model=phong and --model both set"}},
        {{"--sweep", "model=phong", "--font", (work_dir_ / "none.ttf").string()}, 1, {"none.ttf", "file not found"}},
        {{"--font", uiFontPath().string()}, 2, {"--font only applies to contact sheets"}},
    };
    for (const Case& c : cases) {
        std::vector<std::string> arguments{preset, "-o", out};
        arguments.insert(arguments.end(), c.arguments.begin(), c.arguments.end());
        const CommandResult result = runRenderer(arguments, work_dir_ / "command-output.txt");
        EXPECT_EQ(result.exit_code, c.exit_code) << c.arguments.front() << " " << c.arguments.back() << ": " << result.output;
        for (const std::string& expected : c.expected) {
            EXPECT_NE(result.output.find(expected), std::string::npos) << "wanted \"" << expected << "\" in: " << result.output;
        }
        EXPECT_FALSE(fs::exists(out)) << result.output;
    }
}

}  // namespace
}  // namespace shadelab
