// Which example presets and OBJ files the explorer offers.
#include "example_files.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace shadelab::app
