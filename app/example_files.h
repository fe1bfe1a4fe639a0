// example_files.h — where the explorer finds the example presets and OBJ models it offers.
//
// Folders searched, in order (missing ones are skipped, duplicates removed):
//   1. SHADELAB_EXAMPLES_DIR, the source tree's examples/ (a compile definition, for the build tree);
//   2. <folder of the executable>/examples;
//   3. <folder of the executable>/../share/shadelab/examples (an installed layout).
#pragma once

#include <filesystem>
#include <vector>

namespace shadelab::app {

struct ExampleFiles {
    std::vector<std::filesystem::path> presets;  // *.json directly inside the folders, sorted by name
    std::vector<std::filesystem::path> objs;     // *.obj inside the folders or their sub-folders, sorted
};

// The candidate folders above that exist, as absolute canonical paths.
std::vector<std::filesystem::path> exampleFolders();
// Lists the examples in `folders` (never throws: unreadable folders are skipped).
ExampleFiles findExampleFiles(const std::vector<std::filesystem::path>& folders);

}  // namespace shadelab::app
