// example_files.h — where the explorer finds the example presets and OBJ models it offers.
//
// The folder searched is examplesDir() (common/data_dir.h): the source tree's examples/ when run from
// the build tree, PREFIX/share/shadelab/examples when installed in PREFIX.
#pragma once

#include <filesystem>
#include <string>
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

// A preset found by listPresets, with the name the Open dialog shows for it.
struct ListedPreset {
    std::filesystem::path path;  // absolute
    std::string label;           // relative to the folder it was found in: "gold-sphere.json", "lecture/01-ambient-only.json"
};
// Every preset in `folders` and their sub-folders (at most four levels deep), sorted by label, then
// path. Only JSON files that are presets (an object with the "shadelab" version key) are listed, so a
// lecture or challenge definition beside them is left out. Never throws: unreadable folders and files
// are skipped.
std::vector<ListedPreset> listPresets(const std::vector<std::filesystem::path>& folders);

}  // namespace shadelab::app
