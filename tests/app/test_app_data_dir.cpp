// Where the binaries read their examples and shaders (app/common/data_dir.h): the source tree from the
// build tree, PREFIX/share/shadelab when installed, wherever the installed tree was copied to.
#include "common/data_dir.h"

#include <gtest/gtest.h>

#include <unistd.h>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

// A scratch folder holding a build tree, a source tree and prefixes, removed afterwards.
struct Scratch {
    fs::path root = fs::temp_directory_path() / ("shadelab-data-dir-" + std::to_string(::getpid()));
    Scratch() {
        fs::remove_all(root);
        for (const char* d : {"src/examples", "src/shaders", "src/build/default/app", "src/build/default2/app",
                              "usr/bin", "usr/share/shadelab/examples", "copy/opt/bin"}) {
            fs::create_directories(root / d);
        }
    }
    ~Scratch() { fs::remove_all(root); }
    // The layout of an executable in `exe_dir` (relative to root) of a binary configured with the
    // scratch source tree and its build/default.
    DataLayout resolve(const fs::path& exe_dir, const fs::path& build_dir = "src/build/default") const {
        return resolveDataLayout(root / exe_dir, root / build_dir, root / "src");
    }
};

// `layout` is the installed one of the prefix `prefix` (an existing folder).
void expectInstalledIn(const DataLayout& layout, const fs::path& prefix) {
    EXPECT_FALSE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(prefix) / "share/shadelab/examples");
    EXPECT_EQ(layout.shaders, fs::canonical(prefix) / "share/shadelab/shaders");
}

TEST(DataDir, BuildTreeUsesTheSourceTree) {
    const Scratch s;
    const DataLayout layout = s.resolve("src/build/default/app");
    EXPECT_TRUE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "src/examples"));
    EXPECT_EQ(layout.shaders, fs::canonical(s.root / "src/shaders"));
    // The build folder itself counts, and a trailing separator or ".." changes nothing.
    EXPECT_TRUE(s.resolve("src/build/default", "src/build/default/").build_tree);
    EXPECT_TRUE(s.resolve("src/build/x/../default/app").build_tree);
}

TEST(DataDir, ASiblingBuildFolderIsNotTheBuildTree) {
    const Scratch s;
    // build/default2 starts with the characters of build/default but is another folder.
    expectInstalledIn(s.resolve("src/build/default2/app"), s.root / "src/build/default2");
}

TEST(DataDir, InstalledLayoutIsShareNextToBin) {
    const Scratch s;
    expectInstalledIn(s.resolve("usr/bin"), s.root / "usr");
    // The binary of a package: its build and source folders do not exist on this machine.
    expectInstalledIn(resolveDataLayout(s.root / "usr/bin", "/nonexistent/shadelab/build", "/nonexistent/shadelab"),
                      s.root / "usr");
}

TEST(DataDir, RelocatedCopyFindsItsOwnShare) {
    const Scratch s;
    // An installed tree copied to another prefix reads the copy's data, not the original prefix's.
    expectInstalledIn(s.resolve("copy/opt/bin"), s.root / "copy/opt");
}

TEST(DataDir, SymlinkedPrefixesAreResolved) {
    const Scratch s;
    fs::create_directory_symlink(s.root / "usr", s.root / "usr-link");
    fs::create_directory_symlink(s.root / "src/build", s.root / "build-link");
    // Reached through a link to the prefix: the data of the real prefix.
    expectInstalledIn(s.resolve("usr-link/bin"), s.root / "usr");
    // Configured through a link to the build folder: the real folder is still the build tree.
    EXPECT_TRUE(s.resolve("src/build/default/app", "build-link/default").build_tree);
}

TEST(DataDir, ThisTestBinaryRunsFromTheBuildTree) {
    const DataLayout& layout = dataLayout();
    EXPECT_TRUE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(SHADELAB_EXAMPLES_DIR));
    EXPECT_EQ(examplesDir(), layout.examples);
    EXPECT_TRUE(fs::is_regular_file(shaderSourceDir() / "surface.frag"));
}

}  // namespace
}  // namespace shadelab::app
