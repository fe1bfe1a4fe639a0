// The shader folder watch reports additions, edits and removals of shader files, and only those.
#include "shader_watch.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

class ShaderWatchTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::random_device seed;
        folder_ = fs::temp_directory_path() / ("shadelab-watch-" + std::to_string(seed()));
        fs::create_directories(folder_);
        write("surface.frag", "void main() {}\n");
        write("lighting.glsl", "// lighting\n");
    }
    void TearDown() override { fs::remove_all(folder_); }

    void write(const std::string& name, const std::string& text) {
        std::ofstream(folder_ / name, std::ios::binary | std::ios::trunc) << text;
    }
    // Moves a file's time forward: a same-second rewrite of the same size would otherwise be invisible
    // on a filesystem with coarse timestamps.
    void touch(const std::string& name) {
        fs::last_write_time(folder_ / name, fs::last_write_time(folder_ / name) + std::chrono::seconds(2));
    }

    fs::path folder_;
};

TEST_F(ShaderWatchTest, NothingChangedReportsNothing) {
    ShaderFolderWatch watch(folder_);
    EXPECT_EQ(watch.fileCount(), 2u);
    EXPECT_TRUE(watch.problem().empty());
    EXPECT_TRUE(watch.poll().empty());
    EXPECT_TRUE(watch.poll().empty());
}

TEST_F(ShaderWatchTest, AnEditIsReportedOnce) {
    ShaderFolderWatch watch(folder_);
    write("surface.frag", "void main() { syntax error }\n");  // a different size
    EXPECT_EQ(watch.poll(), std::vector<std::string>{"surface.frag"});
    EXPECT_TRUE(watch.poll().empty()) << "the same change is not reported twice";
    touch("lighting.glsl");  // same size, newer time
    EXPECT_EQ(watch.poll(), std::vector<std::string>{"lighting.glsl"});
}

TEST_F(ShaderWatchTest, AddedAndRemovedFilesAreReportedSorted) {
    ShaderFolderWatch watch(folder_);
    write("extra.vert", "void main() {}\n");
    fs::remove(folder_ / "lighting.glsl");
    EXPECT_EQ(watch.poll(), (std::vector<std::string>{"extra.vert", "lighting.glsl"}));
    EXPECT_EQ(watch.fileCount(), 2u);
}

TEST_F(ShaderWatchTest, OtherFilesAndFoldersAreIgnored) {
    ShaderFolderWatch watch(folder_);
    write("notes.txt", "not a shader\n");
    write("surface.frag.swp", "editor swap file\n");
    fs::create_directories(folder_ / "include.glsl");
    EXPECT_TRUE(watch.poll().empty());
    EXPECT_TRUE(isShaderFileName("a.glsl"));
    EXPECT_TRUE(isShaderFileName("a.vert"));
    EXPECT_FALSE(isShaderFileName("a.h"));
    EXPECT_FALSE(isShaderFileName("glsl"));
}

TEST_F(ShaderWatchTest, AMissingFolderIsAProblemNotAnError) {
    ShaderFolderWatch watch(folder_ / "nope");
    EXPECT_NE(watch.problem().find("does not exist"), std::string::npos) << watch.problem();
    EXPECT_EQ(watch.fileCount(), 0u);
    fs::create_directories(folder_ / "nope");
    std::ofstream(folder_ / "nope" / "a.frag") << "x";
    EXPECT_EQ(watch.poll(), std::vector<std::string>{"a.frag"}) << "files count as added once the folder appears";
    EXPECT_TRUE(watch.problem().empty());
}

}  // namespace
}  // namespace shadelab::app
