// Which example presets and OBJ files the explorer offers, and the recursive preset listing of the
// Open dialog.
#include "document.h"
#include "example_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

TEST(ExampleFiles, ListsPresetsAndModelsSortedByName) {
    const fs::path root = fs::temp_directory_path() / ("shadelab-app-examples-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "models" / "more");
    for (const fs::path& p : {root / "b_red.json", root / "a_gold.JSON", root / "notes.txt", root / "models" / "cube.obj",
                              root / "models" / "more" / "bunny.OBJ", root / "models" / "inner.json"}) {
        std::ofstream(p) << "x";
    }
    const ExampleFiles files = findExampleFiles({root, root / "missing-folder"});
    ASSERT_EQ(files.presets.size(), 2u) << "only *.json directly in the folder";
    EXPECT_EQ(files.presets[0].filename(), "a_gold.JSON");
    EXPECT_EQ(files.presets[1].filename(), "b_red.json");
    ASSERT_EQ(files.objs.size(), 2u) << "*.obj in sub-folders too";
    EXPECT_EQ(files.objs[0].filename(), "bunny.OBJ");
    EXPECT_EQ(files.objs[1].filename(), "cube.obj");
    fs::remove_all(root);
}

TEST(ExampleFiles, TheSourceTreesExamplesAreFound) {
    const std::vector<fs::path> folders = exampleFolders();
    const fs::path source_examples = fs::canonical(SHADELAB_EXAMPLES_DIR);
    EXPECT_NE(std::find(folders.begin(), folders.end(), source_examples), folders.end());
    const ExampleFiles files = findExampleFiles(folders);
    // The foundation issue asks for at least five examples in examples/.
    EXPECT_GE(files.presets.size(), 5u);
}

TEST(ListPresets, RecursiveWithRelativeLabelsAndOnlyPresets) {
    const fs::path root = fs::temp_directory_path() / ("shadelab-app-list-presets-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "examples" / "lecture");
    fs::create_directories(root / "mine");
    const auto put = [](const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; };
    put(root / "examples" / "gold.json", R"({"shadelab": 1})");
    put(root / "examples" / "lecture" / "01-ambient.json", R"({"shadelab": 1, "name": "x"})");
    put(root / "examples" / "lecture" / "lecture.json", R"({"shadelab_lecture": 1, "steps": []})");
    put(root / "examples" / "broken.json", "not json");
    put(root / "examples" / "notes.txt", R"({"shadelab": 1})");
    put(root / "mine" / "a.json", R"({"shadelab": 1})");
    const std::vector<ListedPreset> listed = listPresets({root / "examples", root / "mine", root / "missing"});
    std::vector<std::string> labels;
    for (const ListedPreset& p : listed) labels.push_back(p.label);
    EXPECT_EQ(labels, (std::vector<std::string>{"a.json", "gold.json", "lecture/01-ambient.json"}));
    ASSERT_EQ(listed.size(), 3u);
    EXPECT_EQ(listed[2].path, root / "examples" / "lecture" / "01-ambient.json");
    fs::remove_all(root);
}

TEST(ListPresets, TheSourceTreesLectureAndChallengesAreListed) {
    const std::vector<ListedPreset> listed = listPresets(exampleFolders());
    const auto has = [&](const std::string& label) {
        return std::any_of(listed.begin(), listed.end(), [&](const ListedPreset& p) { return p.label == label; });
    };
    EXPECT_TRUE(has("gold-sphere.json"));
    EXPECT_TRUE(has("lecture/01-ambient-only.json"));
    EXPECT_TRUE(has("challenges/gold.json"));
    EXPECT_FALSE(has("lecture/lecture.json")) << "the lecture's step list is not a preset";
    for (const ListedPreset& p : listed) EXPECT_TRUE(isReadOnlyPath(p.path, exampleFolders())) << p.path;
}

}  // namespace
}  // namespace shadelab::app
