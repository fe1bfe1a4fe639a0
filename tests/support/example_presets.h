// example_presets.h — every preset among the examples, sorted: the examples, the lecture's steps and
// the challenges' targets (their index files, lecture.json and challenges.json, are not presets).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::testing {

inline std::vector<std::filesystem::path> examplePresets(const std::filesystem::path& examples_dir) {
    std::vector<std::filesystem::path> presets;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(examples_dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() == ".json" && name != "lecture.json" && name != "challenges.json")
            presets.push_back(entry.path());
    }
    std::sort(presets.begin(), presets.end());
    return presets;
}

}  // namespace shadelab::testing
