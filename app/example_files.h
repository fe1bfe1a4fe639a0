// example_files.h — where the explorer finds the example presets and OBJ models it offers.
//
// The folder searched is examplesDir() (common/data_dir.h): the source tree's examples/ when run from
// the build tree, PREFIX/share/shadelab/examples when installed in PREFIX.
#pragma once

#include <filesystem>
#include <vector>

namespace shadelab::app {

struct ExampleFiles {
    std::vector<std::filesystem::path> presets;  // *.json directly inside the folders, sorted by name
    std::vector<std::filesystem::path> objs;     // *.obj inside the folders or their sub-folders, sorted
};

// The folder above if it exists, as an absolute canonical path (an empty list if it does not).
std::vector<std::filesystem::path> exampleFolders();
// Lists the examples in `folders` (never throws: unreadable folders are skipped).
ExampleFiles findExampleFiles(const std::vector<std::filesystem::path>& folders);

}  // namespace shadelab::app
