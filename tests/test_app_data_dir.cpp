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
};

TEST(DataDir, BuildTreeUsesTheSourceTree) {
    const Scratch s;
    const DataLayout layout = resolveDataLayout(s.root / "src/build/default/app", s.root / "src/build/default", s.root / "src");
    EXPECT_TRUE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "src/examples"));
    EXPECT_EQ(layout.shaders, fs::canonical(s.root / "src/shaders"));
    // The build folder itself counts, and a trailing separator or ".." changes nothing.
    EXPECT_TRUE(resolveDataLayout(s.root / "src/build/default", s.root / "src/build/default/", s.root / "src").build_tree);
    EXPECT_TRUE(resolveDataLayout(s.root / "src/build/x/../default/app", s.root / "src/build/default", s.root / "src").build_tree);
}

TEST(DataDir, ASiblingBuildFolderIsNotTheBuildTree) {
    const Scratch s;
    // build/default2 starts with the characters of build/default but is another folder.
    const DataLayout layout = resolveDataLayout(s.root / "src/build/default2/app", s.root / "src/build/default", s.root / "src");
    EXPECT_FALSE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "src/build/default2") / "share/shadelab/examples");
}

TEST(DataDir, InstalledLayoutIsShareNextToBin) {
    const Scratch s;
    const DataLayout layout = resolveDataLayout(s.root / "usr/bin", s.root / "src/build/default", s.root / "src");
    EXPECT_FALSE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "usr") / "share/shadelab/examples");
    EXPECT_EQ(layout.shaders, fs::canonical(s.root / "usr") / "share/shadelab/shaders");
}

TEST(DataDir, InstalledWhileTheBuildTreeIsGone) {
    const Scratch s;
    // The binary of a package: its build and source folders do not exist on this machine.
    const DataLayout layout = resolveDataLayout(s.root / "usr/bin", "/nonexistent/shadelab/build", "/nonexistent/shadelab");
    EXPECT_FALSE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "usr") / "share/shadelab/examples");
}

TEST(DataDir, RelocatedCopyFindsItsOwnShare) {
    const Scratch s;
    // An installed tree copied to another prefix reads the copy's data, not the original prefix's.
    const DataLayout layout = resolveDataLayout(s.root / "copy/opt/bin", s.root / "src/build/default", s.root / "src");
    EXPECT_FALSE(layout.build_tree);
    EXPECT_EQ(layout.examples, fs::canonical(s.root / "copy/opt") / "share/shadelab/examples");
}

TEST(DataDir, SymlinkedPrefixesAreResolved) {
    const Scratch s;
    fs::create_directory_symlink(s.root / "usr", s.root / "usr-link");
    fs::create_directory_symlink(s.root / "src/build", s.root / "build-link");
    // Reached through a link to the prefix: the data of the real prefix.
    const DataLayout installed = resolveDataLayout(s.root / "usr-link/bin", s.root / "src/build/default", s.root / "src");
    EXPECT_EQ(installed.examples, fs::canonical(s.root / "usr") / "share/shadelab/examples");
    // Configured through a link to the build folder: the real folder is still the build tree.
    EXPECT_TRUE(resolveDataLayout(s.root / "src/build/default/app", s.root / "build-link/default", s.root / "src").build_tree);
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
