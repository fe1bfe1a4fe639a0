// Contact sheets without GL (cpu tier): parsing --sweep arguments, field paths, applying sweeps to a
// preset, the grid's order and labels, its layout, and the label text raster.
#include "shadelab/contact_sheet.h"
#include "shadelab/field_edit.h"
#include "shadelab/preset.h"
#include "shadelab/font_lookup.h"
#include "shadelab/text_raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

fs::path examplesDir() { return fs::path(SHADELAB_EXAMPLES_DIR); }

// Runs `action`, which must throw E, and returns the message.
template <typename E, typename F>
std::string messageOf(F&& action) {
    try {
        action();
    } catch (const E& error) {
        return error.what();
    }
    ADD_FAILURE() << "expected an exception";
    return {};
}

LoadedPreset goldSphere() { return loadPreset(examplesDir() / "gold-sphere.json"); }

ContactSheetPlan planFor(const Scene& base, const std::vector<std::string>& arguments,
                         std::size_t max_cells = kMaxContactSheetCells) {
    std::vector<Sweep> sweeps;
    for (const std::string& argument : arguments) sweeps.push_back(parseSweep(argument));
    return planContactSheet(base, sweeps, examplesDir(), "gold-sphere.json", max_cells);
}

std::string planError(const Scene& base, const std::vector<std::string>& arguments,
                      std::size_t max_cells = kMaxContactSheetCells) {
    return messageOf<ContactSheetError>([&] { planFor(base, arguments, max_cells); });
}

// --- sweep arguments -------------------------------------------------------------------------------

TEST(SweepParse, NumbersKeepTheTextTheyWereGivenAsLabels) {
    const Sweep sweep = parseSweep("material.shininess=5, 10.5 ,150");
    EXPECT_EQ(sweep.argument, "material.shininess=5, 10.5 ,150");
    EXPECT_EQ(sweep.field, "material.shininess");
    EXPECT_EQ(sweep.json_pointer, "/material/shininess");
    EXPECT_EQ(sweep.values, (std::vector<std::string>{"5", "10.5", "150"}));
    EXPECT_EQ(sweep.labels, (std::vector<std::string>{"5", "10.5", "150"}));
}

TEST(SweepParse, BareWordsAreStrings) {
    const Sweep sweep = parseSweep("model=phong,blinn-phong");
    EXPECT_EQ(sweep.values, (std::vector<std::string>{"\"phong\"", "\"blinn-phong\""}));
    EXPECT_EQ(sweep.labels, (std::vector<std::string>{"phong", "blinn-phong"}));
}

TEST(SweepParse, QuotedStringsMayHoldCommasAndBrackets) {
    const Sweep sweep = parseSweep(R"(name="a, [b]",c)");
    EXPECT_EQ(sweep.values, (std::vector<std::string>{R"("a, [b]")", R"("c")"}));
    EXPECT_EQ(sweep.labels, (std::vector<std::string>{"a, [b]", "c"}));
}

TEST(SweepParse, ListsKeepTheirCommas) {
    const Sweep sweep = parseSweep("lights[0].color=[1,0,0],[0, 1, 0.5]");
    EXPECT_EQ(sweep.json_pointer, "/lights/0/color");
    EXPECT_EQ(sweep.values, (std::vector<std::string>{"[1,0,0]", "[0,1,0.5]"}));
    EXPECT_EQ(sweep.labels, (std::vector<std::string>{"[1,0,0]", "[0, 1, 0.5]"}));
}

TEST(SweepParse, BooleansAndObjectsAreJson) {
    EXPECT_EQ(parseSweep("options.energy_normalized=false,true").values,
              (std::vector<std::string>{"false", "true"}));
    EXPECT_EQ(parseSweep(R"(options.terms={"ambient":false},{"specular":false})").values,
              (std::vector<std::string>{R"({"ambient":false})", R"({"specular":false})"}));
}

TEST(SweepParse, MalformedArgumentsNameTheArgumentAndTheProblem) {
    struct Case {
        const char* argument;
        const char* expected;
    };
    const Case cases[] = {
        {"material.shininess", "expected FIELD=V1,V2"},
        {"=5,10", "field path \"\": empty"},
        {"material.shininess=", "no values after '='"},
        {"material.shininess=  ", "no values after '='"},
        {"material.shininess=5,,10", "value 2 of 3 is empty"},
        {"material.shininess=5,", "value 2 of 2 is empty"},
        {"lights[0].color=[1,0,0],[0,1", "']' missing"},
        {"lights[0].color=[1,0,0]],[0,1,0]", "unbalanced ']'"},
        {"lights[0].color=[1,0,0}", "unbalanced '}'"},
        {R"(name="open)", "a quoted value is not closed"},
        {"material.shininess=5x", "value \"5x\" is not a JSON value"},
        {"material.shininess=-", "value \"-\" is not a JSON value"},
        {"material.shinin ess=5", "unexpected ' '"},
    };
    for (const Case& c : cases) {
        const std::string message = messageOf<ContactSheetError>([&] { parseSweep(c.argument); });
        EXPECT_NE(message.find(std::string("--sweep ") + c.argument), std::string::npos) << message;
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.argument << " -> " << message;
    }
}

// --- field paths -------------------------------------------------------------------------------------

TEST(FieldPath, BecomesAJsonPointer) {
    EXPECT_EQ(fieldPathToJsonPointer("model"), "/model");
    EXPECT_EQ(fieldPathToJsonPointer("material.shininess"), "/material/shininess");
    EXPECT_EQ(fieldPathToJsonPointer("lights[0].color"), "/lights/0/color");
    EXPECT_EQ(fieldPathToJsonPointer("lights[12].color[2]"), "/lights/12/color/2");
    EXPECT_EQ(fieldPathToJsonPointer("options.terms.specular"), "/options/terms/specular");
    EXPECT_EQ(fieldPathToJsonPointer("_a1.b_2"), "/_a1/b_2");
}

TEST(FieldPath, MalformedPathsAreRefusedWithTheReason) {
    struct Case {
        const char* path;
        const char* expected;
    };
    const Case cases[] = {
        {"", "empty"},
        {".model", "starts with '.'"},
        {"material.", "ends with '.'"},
        {"material..shininess", "expected a field name"},
        {"[0].color", "starts with an index"},
        {"lights[x].color", "\"x\" is not a non-negative whole number"},
        {"lights[-1].color", "\"-1\" is not a non-negative whole number"},
        {"lights[].color", "\"\" is not a non-negative whole number"},
        {"lights[01]", "leading zero"},
        {"lights[0", "is not closed"},
        {"lights[0]color", "expected '.' or '['"},
        {"1model", "expected a field name"},
        {"material/shininess", "unexpected '/'"},
        {"lights[99999999999]", "too large"},
    };
    for (const Case& c : cases) {
        const std::string message = messageOf<FieldEditError>([&] { fieldPathToJsonPointer(c.path); });
        EXPECT_NE(message.find(std::string("\"") + c.path + "\""), std::string::npos) << message;
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.path << " -> " << message;
    }
}

// --- applying sweeps -----------------------------------------------------------------------------------

TEST(ContactSheetPlan, LastSweepVariesAlongColumnsAndOnlyTheSweptFieldsChange) {
    const Scene base = goldSphere().scene;
    const ContactSheetPlan plan = planFor(base, {"material.shininess=5,10,50,150", "model=phong,blinn-phong"});
    ASSERT_EQ(plan.rows, 4);
    ASSERT_EQ(plan.columns, 2);
    ASSERT_EQ(plan.cells.size(), 8u);
    EXPECT_EQ(plan.title, "Gold sphere");
    const double shininess[] = {5, 10, 50, 150};
    const LightingModel models[] = {LightingModel::Phong, LightingModel::BlinnPhong};
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 2; ++column) {
            const ContactSheetCell& cell = plan.cell(row, column);
            EXPECT_EQ(cell.row, row);
            EXPECT_EQ(cell.column, column);
            EXPECT_EQ(cell.value_indices, (std::vector<std::size_t>{std::size_t(row), std::size_t(column)}));
            Scene expected = base;
            expected.objects[0].material.shininess = shininess[row];
            expected.model = models[column];
            EXPECT_EQ(cell.scene, expected) << "cell " << row << ", " << column;
        }
    }
    EXPECT_EQ(plan.column_labels, (std::vector<std::string>{"model = phong", "model = blinn-phong"}));
    ASSERT_EQ(plan.row_labels.size(), 4u);
    EXPECT_EQ(plan.row_labels[0], (std::vector<std::string>{"material.shininess = 5"}));
    EXPECT_EQ(plan.row_labels[3], (std::vector<std::string>{"material.shininess = 150"}));
    EXPECT_THROW(plan.cell(4, 0), std::out_of_range);
    EXPECT_THROW(plan.cell(0, -1), std::out_of_range);
}

TEST(ContactSheetPlan, RowsEnumerateTheProductOfTheEarlierSweepsFirstSlowest) {
    const Scene base = goldSphere().scene;
    const ContactSheetPlan plan =
        planFor(base, {"shading=flat,gouraud,phong", "lights[0].color=[1,1,1],[1,0,0]", "model=phong,blinn-phong"});
    ASSERT_EQ(plan.rows, 6);
    ASSERT_EQ(plan.columns, 2);
    const ShadingModel shadings[] = {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong};
    const Vec3 colours[] = {Vec3{1, 1, 1}, Vec3{1, 0, 0}};
    for (int row = 0; row < 6; ++row) {
        for (int column = 0; column < 2; ++column) {
            const Scene& scene = plan.cell(row, column).scene;
            EXPECT_EQ(scene.shading, shadings[row / 2]) << row;
            EXPECT_EQ(scene.lights[0].color, colours[row % 2]) << row;
            EXPECT_EQ(scene.model, column == 0 ? LightingModel::Phong : LightingModel::BlinnPhong);
        }
        EXPECT_EQ(plan.row_labels[row].size(), 2u);
    }
    EXPECT_EQ(plan.row_labels[3], (std::vector<std::string>{"shading = gouraud", "lights[0].color = [1,0,0]"}));
}

TEST(ContactSheetPlan, OneSweepMakesOneRowWithoutRowLabels) {
    const ContactSheetPlan plan = planFor(goldSphere().scene, {"camera.fov_deg=20,45,90"});
    EXPECT_EQ(plan.rows, 1);
    EXPECT_EQ(plan.columns, 3);
    EXPECT_TRUE(plan.row_labels.empty());
    EXPECT_EQ(plan.cell(0, 2).scene.camera.fov_deg, 90.0);
}

TEST(ContactSheetPlan, OneComponentOfAListCanBeSwept) {
    const Scene base = goldSphere().scene;
    const ContactSheetPlan plan = planFor(base, {"lights[0].color[1]=0.25,0.5"});
    Scene expected = base;
    expected.lights[0].color.y = 0.25;
    EXPECT_EQ(plan.cell(0, 0).scene, expected);
    expected.lights[0].color.y = 0.5;
    EXPECT_EQ(plan.cell(0, 1).scene, expected);
}

TEST(ContactSheetPlan, FieldsLeftOutOfTheFileCanStillBeSwept) {
    // A file with nothing but the version: every field has its default, and the sweep still applies.
    const Scene base = parsePreset(R"({"shadelab": 1})").scene;
    const ContactSheetPlan plan = planFor(base, {"model=phong,blinn-phong", "options.specular=pow,schlick"});
    EXPECT_EQ(plan.cell(0, 1).scene.options.specular_approx, SpecularApprox::Schlick);
    EXPECT_EQ(plan.cell(0, 1).scene.model, LightingModel::Phong);
    EXPECT_EQ(plan.cell(1, 0).scene.model, LightingModel::BlinnPhong);
}

TEST(ContactSheetPlan, AKnownFieldTheCanonicalJsonLeavesOutIsAccepted) {
    // presetToJson leaves a point light's cutoff_deg out (it is unused); the preset still knows it.
    const Scene base = goldSphere().scene;
    ASSERT_EQ(base.lights[0].type, LightType::Point);
    const ContactSheetPlan plan = planFor(base, {"lights[0].cutoff_deg=30,60"});
    EXPECT_EQ(plan.cell(0, 0).scene.lights[0].cutoff_deg, 30.0);
    EXPECT_EQ(plan.cell(0, 1).scene.lights[0].cutoff_deg, 60.0);
}

TEST(ContactSheetPlan, AWholeLightCanBeSweptAndIsValidatedAsOne) {
    const Scene base = goldSphere().scene;
    const ContactSheetPlan plan = planFor(
        base, {R"(lights[0]={"type":"point","position":[3,3,4]},{"type":"spot","position":[0,0,3],"direction":[0,0,-1],"cutoff_deg":20})"});
    EXPECT_EQ(plan.cell(0, 0).scene.lights[0].type, LightType::Point);
    EXPECT_EQ(plan.cell(0, 1).scene.lights[0].type, LightType::Spot);
    EXPECT_EQ(plan.cell(0, 1).scene.lights[0].cutoff_deg, 20.0);
    // Turning the point light into a spot light alone is refused: a spot light needs a direction.
    const std::string message = planError(base, {"lights[0].type=point,spot"});
    EXPECT_NE(message.find("value spot: gold-sphere.json: lights[0].direction: missing"), std::string::npos) << message;
}

TEST(ContactSheetPlan, AnObjMeshResolvesAgainstTheBaseFolder) {
    const LoadedPreset obj = loadPreset(examplesDir() / "obj-nonuniform-scale.json");
    ASSERT_FALSE(obj.resolved_obj.empty());
    const ContactSheetPlan plan = planFor(obj.scene, {"transform.scale[0]=0.5,2"});
    EXPECT_EQ(plan.cell(0, 0).resolved_objs.at(0), obj.resolved_obj);
    EXPECT_EQ(plan.cell(0, 1).scene.objects[0].transform.scale.x, 2.0);
    const std::string message = messageOf<ContactSheetError>([&] {
        planContactSheet(obj.scene, {parseSweep("transform.scale[0]=0.5")}, fs::temp_directory_path() / "no-such-dir",
                         "moved.json");
    });
    EXPECT_NE(message.find("mesh.obj"), std::string::npos) << message;
    EXPECT_NE(message.find("file not found"), std::string::npos) << message;
}

TEST(ContactSheetPlan, AMisspeltFieldIsRefusedWithASuggestion) {
    const std::string message = planError(goldSphere().scene, {"material.shinyness=5,10"});
    EXPECT_NE(message.find("--sweep material.shinyness=5,10"), std::string::npos) << message;
    EXPECT_NE(message.find("material.shinyness: unknown key (not a preset field)"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean \"shininess\""), std::string::npos) << message;

    const std::string top = planError(goldSphere().scene, {"shadingg=flat"});
    EXPECT_NE(top.find("did you mean \"shading\""), std::string::npos) << top;
}

TEST(ContactSheetPlan, ABadValueNamesTheSweepTheValueAndThePresetField) {
    const Scene base = goldSphere().scene;
    const std::string negative = planError(base, {"material.shininess=5,-1"});
    EXPECT_NE(negative.find("--sweep material.shininess=5,-1: value -1: gold-sphere.json: material.shininess: must be ≥ 0, got -1"),
              std::string::npos)
        << negative;
    const std::string name = planError(base, {"model=phong,blin"});
    EXPECT_NE(name.find("value blin"), std::string::npos) << name;
    EXPECT_NE(name.find("model: expected \"phong\", \"blinn-phong\""), std::string::npos) << name;  // every key
    EXPECT_NE(name.find(", got \"blin\""), std::string::npos) << name;
    const std::string type = planError(base, {"material.shininess=high"});
    EXPECT_NE(type.find("material.shininess: expected a number, got \"high\""), std::string::npos) << type;
    const std::string colour = planError(base, {"lights[0].color=[1,0]"});
    EXPECT_NE(colour.find("lights[0].color"), std::string::npos) << colour;
    EXPECT_NE(colour.find("[1, 0]"), std::string::npos) << colour;
}

TEST(ContactSheetPlan, PathsOutsideThePresetAreRefused) {
    const Scene base = goldSphere().scene;
    ASSERT_EQ(base.lights.size(), 2u);
    const std::string past_end = planError(base, {"lights[2].color=[1,0,0]"});
    EXPECT_NE(past_end.find("lights[2]: no such element; lights has 2 element(s)"), std::string::npos) << past_end;
    const std::string into_number = planError(base, {"material.shininess.x=1"});
    EXPECT_NE(into_number.find("material.shininess is a number, so it has no field \"x\""), std::string::npos)
        << into_number;
    const std::string into_list = planError(base, {"lights[0].color.r=1"});
    EXPECT_NE(into_list.find("lights[0].color is a list"), std::string::npos) << into_list;
    const std::string index_object = planError(base, {"material[0]=1"});
    EXPECT_NE(index_object.find("material is an object, not a list"), std::string::npos) << index_object;
    const std::string missing_parent = planError(base, {"camera.lens.focal=1"});
    EXPECT_NE(missing_parent.find("camera.lens: not in the preset"), std::string::npos) << missing_parent;
}

TEST(ContactSheetPlan, ACombinationThatIsInvalidTogetherNamesEverySetting) {
    // near = 50 is fine with the preset's far = 100, and far = 40 with its near = 0.1; together not.
    const std::string message = planError(goldSphere().scene, {"camera.near=0.1,50", "camera.far=40,100"});
    EXPECT_NE(message.find("the combination camera.near = 50, camera.far = 40"), std::string::npos) << message;
    EXPECT_NE(message.find("camera.far: far = 40 must be > near = 50"), std::string::npos) << message;
}

TEST(ContactSheetPlan, OverlappingSweepsAreRefused) {
    const Scene base = goldSphere().scene;
    const std::string same = planError(base, {"model=phong", "model=blinn-phong"});
    EXPECT_NE(same.find("--sweep model=blinn-phong: model overlaps model"), std::string::npos) << same;
    const std::string nested = planError(base, {"lights[0].color=[1,1,1]", "lights[0]={\"type\":\"directional\"}"});
    EXPECT_NE(nested.find("overlaps lights[0].color"), std::string::npos) << nested;
    const std::string component = planError(base, {"lights[0].color=[1,1,1]", "lights[0].color[1]=0.5"});
    EXPECT_NE(component.find("lights[0].color[1] overlaps lights[0].color"), std::string::npos) << component;
    // Neighbouring fields do not overlap.
    EXPECT_EQ(planFor(base, {"lights[0].color=[1,1,1]", "lights[1].color=[0,0,1]"}).cells.size(), 1u);
    EXPECT_EQ(planFor(base, {"options.terms.ambient=true,false", "options.terms.specular=true,false"}).cells.size(), 4u);
}

TEST(ContactSheetPlan, MoreCellsThanTheLimitAreRefusedBeforeAnyIsBuilt) {
    const Scene base = goldSphere().scene;
    const std::string message = planError(base, {"material.shininess=1,2,3", "model=phong,blinn-phong,phong"}, 8);
    EXPECT_NE(message.find("9 cells (3 x 3), over the limit of 8"), std::string::npos) << message;
    // The default limit is 256 cells.
    std::string values = "1";
    for (int i = 2; i <= 17; ++i) values += "," + std::to_string(i);
    const std::string big = planError(base, {"material.shininess=" + values, "camera.fov_deg=" + values});
    EXPECT_NE(big.find("289 cells (17 x 17), over the limit of 256"), std::string::npos) << big;
}

TEST(ContactSheetPlan, NoSweepIsRefused) {
    const std::string message = messageOf<ContactSheetError>(
        [] { planContactSheet(defaultScene(), {}, {}, "default"); });
    EXPECT_NE(message.find("at least one --sweep"), std::string::npos) << message;
}

// --- text --------------------------------------------------------------------------------------------------

Image blankImage(int width, int height, float value) {
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.assign(static_cast<std::size_t>(width) * height, glm::vec4(value, value, value, 1.0f));
    return image;
}

// The bounding box of the pixels whose red channel differs from `background`; width 0 if none.
PixelRect changedBox(const Image& image, float background) {
    int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (image.at(x, y).r != background) {
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
        }
    }
    if (x1 < 0) return {};
    return PixelRect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

TEST(TextRaster, TheDefaultFontIsDejaVuSansFoundByTheLookup) {
    // fonts-dejavu-core is a declared dependency (.ci/install-deps.sh); its absence is a failure.
    std::string problem;
    const fs::path path = uiFontPath(&problem);
    ASSERT_FALSE(path.empty()) << problem;
    EXPECT_EQ(path.filename(), "DejaVuSans.ttf");
    const Font font = Font::loadDefault();
    EXPECT_EQ(font.path(), path);
}

TEST(FontLookup, FontconfigFindsTheUiFamily) {
    const std::optional<FontLocation> found = findFont(kUiFontFamily);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->source, "fontconfig");  // fontconfig knows Debian's font folders
    EXPECT_TRUE(fs::is_regular_file(found->path)) << found->path;
}

TEST(FontLookup, AFamilyThatIsNotInstalledIsNotSilentlySubstituted) {
    // fontconfig answers every query with its best match; a different family must not be accepted.
    EXPECT_FALSE(findFont("No Such Family Shadelab 7").has_value());
}

TEST(TextRaster, FilesThatAreNotFontsAreRefused) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-text-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir);
    {
        std::ofstream(dir / "text.ttf") << "this is not a font, just some text that is long enough";
        std::ifstream real(uiFontPath(), std::ios::binary);
        std::vector<char> head(2000);
        real.read(head.data(), static_cast<std::streamsize>(head.size()));
        std::ofstream(dir / "truncated.ttf", std::ios::binary).write(head.data(), real.gcount());
        std::ofstream(dir / "empty.ttf");
    }
    for (const char* name : {"text.ttf", "truncated.ttf", "empty.ttf"}) {
        const std::string message = messageOf<TextRasterError>([&] { Font::fromFile(dir / name); });
        EXPECT_NE(message.find(name), std::string::npos) << message;
        EXPECT_NE(message.find("not a TrueType/OpenType font"), std::string::npos) << message;
    }
    EXPECT_NE(messageOf<TextRasterError>([&] { Font::fromFile(dir / "missing.ttf"); }).find("file not found"),
              std::string::npos);
    EXPECT_NE(messageOf<TextRasterError>([&] { Font::fromFile(dir); }).find("is a directory"), std::string::npos);
    fs::remove_all(dir);
}

TEST(TextRaster, TextCoversTheBoxItMeasures) {
    const Font font = Font::loadDefault();
    const TextMetrics metrics = font.measureText("Hello, shading", 18.0f);
    EXPECT_GT(metrics.width, 60);
    EXPECT_LT(metrics.width, 18 * 14);
    EXPECT_EQ(metrics.line_height, metrics.ascent + metrics.descent);
    EXPECT_GE(metrics.line_height, 18);
    EXPECT_LE(metrics.line_height, 24);

    Image image = blankImage(300, 60, 0.0f);
    const TextMetrics drawn = font.drawText(image, 20, 10, "Hello, shading", 18.0f, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(drawn.width, metrics.width);
    const PixelRect box = changedBox(image, 0.0f);
    ASSERT_GT(box.width, 0) << "nothing was drawn";
    EXPECT_GE(box.x, 20 - 1);
    EXPECT_LE(box.x + box.width, 20 + metrics.width + 1);
    EXPECT_GE(box.y, 10);
    EXPECT_LE(box.y + box.height, 10 + metrics.line_height);
    EXPECT_GT(box.width, metrics.width * 3 / 4);
    // Solid strokes reach the colour, anti-aliased edges lie between; alpha is untouched; the channels
    // keep the colour's proportions.
    float brightest = 0.0f;
    bool some_partial = false;
    for (const glm::vec4& pixel : image.pixels) {
        brightest = std::max(brightest, pixel.r);
        some_partial = some_partial || (pixel.r > 0.05f && pixel.r < 0.95f);
        EXPECT_EQ(pixel.a, 1.0f);
        EXPECT_NEAR(pixel.g, 0.5f * pixel.r, 1e-6f);
        EXPECT_NEAR(pixel.b, 0.25f * pixel.r, 1e-6f);
    }
    EXPECT_GT(brightest, 0.99f);
    EXPECT_TRUE(some_partial);
}

TEST(TextRaster, TextBlendsOverWhatIsThere) {
    const Font font = Font::loadDefault();
    Image image = blankImage(100, 30, 0.5f);
    font.drawText(image, 2, 2, "Wm", 20.0f, glm::vec3(1.0f));
    for (const glm::vec4& pixel : image.pixels) {
        EXPECT_GE(pixel.r, 0.5f);
        EXPECT_LE(pixel.r, 1.0f);
    }
    EXPECT_GT(changedBox(image, 0.5f).width, 10);
}

TEST(TextRaster, LongerTextIsWiderAndBiggerTextIsTaller) {
    const Font font = Font::loadDefault();
    EXPECT_LT(font.measureText("model", 18.0f).width, font.measureText("model = blinn-phong", 18.0f).width);
    EXPECT_LT(font.measureText("model", 18.0f).width, font.measureText("model", 36.0f).width);
    EXPECT_LT(font.measureText("model", 18.0f).line_height, font.measureText("model", 36.0f).line_height);
    EXPECT_EQ(font.measureText("", 18.0f).width, 0);
    // Non-ASCII text is decoded, not dropped: "×" has a glyph of its own width.
    EXPECT_GT(font.measureText("5 × 4", 18.0f).width, font.measureText("5  4", 18.0f).width);
}

TEST(TextRaster, TextRunningOffTheImageIsClipped) {
    const Font font = Font::loadDefault();
    Image image = blankImage(40, 12, 0.0f);
    font.drawText(image, -15, -6, "clipped on every side", 24.0f, glm::vec3(1.0f));
    EXPECT_GT(changedBox(image, 0.0f).width, 0);
    Image far_away = blankImage(10, 10, 0.0f);
    font.drawText(far_away, 5000, 5000, "nowhere", 18.0f, glm::vec3(1.0f));
    EXPECT_EQ(changedBox(far_away, 0.0f).width, 0);
}

TEST(TextRaster, InvalidUtf8AndBadSizesAreRefused) {
    const Font font = Font::loadDefault();
    EXPECT_NE(messageOf<TextRasterError>([&] { font.measureText("ok\xff", 18.0f); }).find("offset 2"), std::string::npos);
    EXPECT_NE(messageOf<TextRasterError>([&] { font.measureText("\xc3", 18.0f); }).find("truncated"), std::string::npos);
    EXPECT_NE(messageOf<TextRasterError>([&] { font.measureText("\xc0\xaf", 18.0f); }).find("offset 0"), std::string::npos);
    EXPECT_NE(messageOf<TextRasterError>([&] { font.measureText("\xed\xa0\x80", 18.0f); }).find("invalid code point"),
              std::string::npos);
    for (const float size : {0.0f, -3.0f, 513.0f, std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_THROW(font.measureText("a", size), std::invalid_argument) << size;
        Image image = blankImage(4, 4, 0.0f);
        EXPECT_THROW(font.drawText(image, 0, 0, "a", size, glm::vec3(1.0f)), std::invalid_argument) << size;
    }
}

// --- layout and composition -------------------------------------------------------------------------

bool overlaps(const PixelRect& a, const PixelRect& b) {
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}
bool inside(const PixelRect& r, int width, int height) {
    return r.x >= 0 && r.y >= 0 && r.x + r.width <= width && r.y + r.height <= height;
}

TEST(ContactSheetLayout, CellsAndLabelsHaveTheirOwnPlaces) {
    const Font font = Font::loadDefault();
    const ContactSheetPlan plan =
        planFor(goldSphere().scene, {"shading=flat,phong", "material.shininess=5,150", "model=phong,blinn-phong"});
    const ContactSheetLayout layout = layoutContactSheet(plan, 80, 60, font);
    ASSERT_EQ(layout.cells.size(), plan.cells.size());
    ASSERT_EQ(layout.column_headers.size(), 2u);
    ASSERT_EQ(layout.row_headers.size(), 4u);
    std::vector<PixelRect> everything{layout.title};
    for (std::size_t i = 0; i < layout.cells.size(); ++i) {
        const PixelRect& cell = layout.cells[i];
        EXPECT_EQ(cell.width, 80);
        EXPECT_EQ(cell.height, 60);
        EXPECT_TRUE(inside(cell, layout.width, layout.height));
        // Columns run left to right, rows top to bottom; headers sit above their column and rows'
        // labels to the left of their row.
        const int row = plan.cells[i].row, column = plan.cells[i].column;
        if (column > 0) {
            EXPECT_GE(cell.x, layout.cells[i - 1].x + layout.cells[i - 1].width);
        }
        if (row > 0) {
            EXPECT_GE(cell.y, layout.cells[i - 2].y + 60);
        }
        EXPECT_LT(layout.column_headers[column].y + layout.column_headers[column].height, cell.y + 1);
        EXPECT_LE(layout.row_headers[row].x + layout.row_headers[row].width, cell.x);
        everything.push_back(cell);
    }
    for (const PixelRect& header : layout.column_headers) everything.push_back(header);
    for (const PixelRect& header : layout.row_headers) everything.push_back(header);
    for (std::size_t a = 0; a < everything.size(); ++a) {
        EXPECT_TRUE(inside(everything[a], layout.width, layout.height)) << a;
        for (std::size_t b = a + 1; b < everything.size(); ++b) {
            EXPECT_FALSE(overlaps(everything[a], everything[b])) << a << " overlaps " << b;
        }
    }
}

TEST(ContactSheetLayout, ColumnsWidenForLabelsLongerThanACell) {
    const Font font = Font::loadDefault();
    const ContactSheetPlan plan =
        planFor(goldSphere().scene, {R"(name="a deliberately long name, wider than a cell","b")"});
    const ContactSheetLayout layout = layoutContactSheet(plan, 40, 30, font);
    const int label_width = font.measureText(plan.column_labels[0], ContactSheetStyle{}.label_pixel_height).width;
    ASSERT_GT(label_width, 40);
    EXPECT_EQ(layout.column_headers[0].width, label_width);
    EXPECT_FALSE(overlaps(layout.column_headers[0], layout.column_headers[1]));
    EXPECT_GE(layout.cells[1].x - layout.cells[0].x, label_width / 2 + 20);
    EXPECT_EQ(layout.cells[0].width, 40);
}

TEST(ContactSheetLayout, ASheetOverTheSizeLimitIsRefused) {
    const Font font = Font::loadDefault();
    const ContactSheetPlan plan = planFor(goldSphere().scene, {"material.shininess=1,2,3,4,5,6,7,8,9,10"});
    const std::string message = messageOf<ContactSheetError>([&] { layoutContactSheet(plan, 1000, 100, font); });
    EXPECT_NE(message.find("over the limit of 8192 per side"), std::string::npos) << message;
    EXPECT_NE(message.find("use a smaller --size"), std::string::npos) << message;
    EXPECT_THROW(layoutContactSheet(plan, 0, 100, font), std::invalid_argument);
}

TEST(ContactSheetRender, EachCellHoldsItsRenderAndTheRestIsBackgroundOrText) {
    const Font font = Font::loadDefault();
    const ContactSheetPlan plan = planFor(goldSphere().scene, {"material.shininess=5,150", "model=phong,blinn-phong"});
    const ContactSheetLayout layout = layoutContactSheet(plan, 30, 20, font);
    // A stand-in renderer: every pixel encodes its cell and position, so a misplaced copy shows.
    const auto fake = [](const ContactSheetCell& cell, int width, int height) {
        Image image = blankImage(width, height, 0.0f);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                image.at(x, y) = glm::vec4(float(cell.row) + 2.0f, float(cell.column) + 2.0f, float(x) + 2.0f, float(y) + 2.0f);
            }
        }
        return image;
    };
    const ContactSheetStyle style;
    const Image sheet = renderContactSheet(plan, layout, font, fake, style);
    ASSERT_EQ(sheet.width, layout.width);
    ASSERT_EQ(sheet.height, layout.height);
    std::vector<bool> in_cell(sheet.pixels.size(), false);
    for (std::size_t i = 0; i < plan.cells.size(); ++i) {
        const PixelRect& rect = layout.cells[i];
        for (int y = 0; y < rect.height; ++y) {
            for (int x = 0; x < rect.width; ++x) {
                const glm::vec4 expected(float(plan.cells[i].row) + 2.0f, float(plan.cells[i].column) + 2.0f,
                                         float(x) + 2.0f, float(y) + 2.0f);
                ASSERT_EQ(sheet.at(rect.x + x, rect.y + y), expected) << "cell " << i << " at " << x << ", " << y;
                in_cell[static_cast<std::size_t>(rect.y + y) * sheet.width + rect.x + x] = true;
            }
        }
    }
    // Outside the cells every pixel lies between the background and the text colour (labels), alpha 1.
    for (std::size_t p = 0; p < sheet.pixels.size(); ++p) {
        if (in_cell[p]) continue;
        const glm::vec4& pixel = sheet.pixels[p];
        ASSERT_GE(pixel.r, style.background.r - 1e-6f);
        ASSERT_LE(pixel.r, style.text.r + 1e-6f);
        ASSERT_EQ(pixel.a, 1.0f);
    }
    // The title and every header hold text.
    const auto has_text = [&](const PixelRect& rect) {
        for (int y = rect.y; y < rect.y + rect.height; ++y) {
            for (int x = rect.x; x < rect.x + rect.width; ++x) {
                if (sheet.at(x, y).r > 0.8f) return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(has_text(layout.title));
    for (const PixelRect& header : layout.column_headers) EXPECT_TRUE(has_text(header));
    for (const PixelRect& header : layout.row_headers) EXPECT_TRUE(has_text(header));

    const auto wrong_size = [](const ContactSheetCell&, int width, int height) { return blankImage(width + 1, height, 0.0f); };
    EXPECT_THROW(renderContactSheet(plan, layout, font, wrong_size, style), std::runtime_error);
}

TEST(ContactSheetStyle, SrgbOutputDecodesTheColoursSoTheSheetLooksTheSame) {
    const ContactSheetStyle linear = contactSheetStyleFor(false);
    const ContactSheetStyle srgb = contactSheetStyleFor(true);
    EXPECT_EQ(linear.background, ContactSheetStyle{}.background);
    // Encoding the decoded value with the sRGB curve gives back the linear style's stored value.
    const auto encode = [](float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; };
    EXPECT_NEAR(encode(srgb.background.r), linear.background.r, 1e-5f);
    EXPECT_NEAR(encode(srgb.text.g), linear.text.g, 1e-5f);
    EXPECT_LT(srgb.background.r, linear.background.r);
}

}  // namespace
}  // namespace shadelab
