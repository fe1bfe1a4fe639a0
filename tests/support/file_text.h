// file_text.h — the whole of a file as bytes, for tests that compare what a writer left behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace shadelab::testing {

// Empty when the file cannot be opened.
inline std::string readFileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace shadelab::testing
