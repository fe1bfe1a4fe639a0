// data_dir.h — where the binaries find their read-only data: the example presets (with their models
// and textures) and the GLSL sources that "watch shaders" edits.
//
// The rule, decided once per process from the running executable (readlink /proc/self/exe):
//   * Build tree: the executable lies inside the build directory it was compiled in (CMAKE_BINARY_DIR,
//     compiled in) -> the source tree's examples/ and shaders/, so edits show without installing.
//   * Anywhere else (installed, or an installed tree copied to another prefix):
//     <folder of the executable>/../share/shadelab/{examples,shaders}, i.e. PREFIX/bin/X reads
//     PREFIX/share/shadelab. The source tree is never consulted, even when it still exists.
// The folders are returned whether or not they exist; callers report a missing file the way they
// report any unreadable preset.
#pragma once

#include <filesystem>

namespace shadelab::app {

struct DataLayout {
    std::filesystem::path examples;  // the folder holding the example presets (examples/ of the source)
    std::filesystem::path shaders;   // the GLSL folder for live shader editing (shaders/ of the source)
    bool build_tree = false;         // true: the source tree's folders (run from the build tree)
};

// The rule above as a pure function. exe_dir: the folder of the running executable; build_dir and
// source_dir: the build and source directories the binary was configured with. Paths are compared
// after making them absolute and resolving symlinks where they exist, component by component (so
// build/default2 is not inside build/default).
DataLayout resolveDataLayout(const std::filesystem::path& exe_dir, const std::filesystem::path& build_dir,
                             const std::filesystem::path& source_dir);

// The layout of this process (resolveDataLayout of /proc/self/exe and the compiled-in directories),
// computed on first use. Without /proc the executable's folder is unknown and the installed layout of
// the compiled-in install prefix is used.
const DataLayout& dataLayout();

// Shorthands: dataLayout().examples and dataLayout().shaders.
std::filesystem::path examplesDir();
std::filesystem::path shaderSourceDir();

}  // namespace shadelab::app
