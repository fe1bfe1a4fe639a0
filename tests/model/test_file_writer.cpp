// The one file writer (file_writer.h): what it does to each kind of target, and that a failure never
// damages what was there. Every case runs in a fresh folder under the temporary directory.
#include "shadelab/file_writer.h"
#include "shadelab/image.h"

#include "file_text.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using shadelab::testing::readFileText;

void writeRaw(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

class FileWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadelab-file-writer-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ignored);
        fs::remove_all(dir_, ignored);
    }
    // Every entry of the folder but `keep`: nothing may be left behind.
    std::vector<std::string> strayFiles(std::initializer_list<std::string> keep) const {
        std::vector<std::string> stray;
        for (const fs::directory_entry& entry : fs::directory_iterator(dir_)) {
            const std::string name = entry.path().filename().string();
            if (std::find(keep.begin(), keep.end(), name) == keep.end()) stray.push_back(name);
        }
        return stray;
    }
    fs::path dir_;
};

Image smallImage(float red) {
    Image image;
    image.width = 5;
    image.height = 3;
    image.pixels.assign(15, glm::vec4(red, 0.25f, 0.75f, 1.0f));
    return image;
}

TEST_F(FileWriterTest, NewFileIsCreatedAndRegularFileReplacedKeepingItsMode) {
    const fs::path path = dir_ / "out.txt";
    writeFile(path, "first");
    EXPECT_EQ(readFileText(path), "first");
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    writeFile(path, "second, longer");
    EXPECT_EQ(readFileText(path), "second, longer");
    struct stat info {};
    ASSERT_EQ(::stat(path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 07777, 0640u);
    EXPECT_TRUE(strayFiles({"out.txt"}).empty());
}

TEST_F(FileWriterTest, SymlinkKeepsTheLinkAndReplacesItsTarget) {
    const fs::path real = dir_ / "real.png";
    const fs::path link = dir_ / "link.png";
    writeRaw(real, "old bytes");
    fs::create_symlink("real.png", link);  // relative, as `ln -s real.png link.png` makes it
    writePng(smallImage(1.0f), link);
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(fs::read_symlink(link), fs::path("real.png"));
    const Image read = readPng(real);
    EXPECT_EQ(read.width, 5);
    EXPECT_FLOAT_EQ(read.at(0, 0).r, 1.0f);
    EXPECT_TRUE(strayFiles({"real.png", "link.png"}).empty());
}

TEST_F(FileWriterTest, ChainedAndDanglingSymlinksWriteTheFinalTarget) {
    fs::create_directories(dir_ / "sub");
    fs::create_symlink(dir_ / "sub" / "final.txt", dir_ / "b");  // absolute, dangling
    fs::create_symlink("b", dir_ / "a");
    writeFile(dir_ / "a", "through two links");
    EXPECT_EQ(readFileText(dir_ / "sub" / "final.txt"), "through two links");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "a")));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "b")));
}

TEST_F(FileWriterTest, SymlinkLoopIsRefusedWithTheReason) {
    fs::create_symlink("loop2", dir_ / "loop1");
    fs::create_symlink("loop1", dir_ / "loop2");
    try {
        writeFile(dir_ / "loop1", "x");
        FAIL() << "a symlink loop was written";
    } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("Too many levels of symbolic links"), std::string::npos) << e.what();
    }
}

TEST_F(FileWriterTest, FifoIsWrittenInPlaceAndItsReaderDecodesThePng) {
    const fs::path fifo = dir_ / "pipe.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] { received = readFileText(fifo); });
    writePng(smallImage(0.5f), fifo);
    reader.join();
    struct stat info {};
    ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode)) << "the FIFO was replaced";
    // Decode what came through the pipe.
    const fs::path copy = dir_ / "copy.png";
    writeRaw(copy, received);
    const Image read = readPng(copy);
    EXPECT_EQ(read.width, 5);
    EXPECT_EQ(read.height, 3);
    EXPECT_NEAR(read.at(4, 2).r, 128.0f / 255.0f, 1e-6f);
}

TEST_F(FileWriterTest, DevNullTakesTheBytes) {
    if (!fs::exists("/dev/null")) GTEST_SKIP() << "no /dev/null";
    EXPECT_NO_THROW(writeFile("/dev/null", "discarded"));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// ENOSPC on every write: /dev/full, and a device node of the same kind (c 1 7) inside the test folder
// where the tests may make one (as root), which shows the node is never replaced.
void expectNoSpace(const fs::path& device) {
    try {
        writePng(smallImage(1.0f), device);
        FAIL() << "writing " << device << " succeeded";
    } catch (const WriteError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
        EXPECT_NE(message.find(device.string()), std::string::npos) << message;
    }
    EXPECT_TRUE(fs::is_character_file(device)) << device << " was replaced";
}

TEST_F(FileWriterTest, DevFullFailsWithNoSpaceAndStaysADevice) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
    expectNoSpace("/dev/full");
}

TEST_F(FileWriterTest, FullDeviceNodeInAFolderIsNeverReplaced) {
    const fs::path node = dir_ / "full";
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) GTEST_SKIP() << "cannot mknod here (not root)";
    expectNoSpace(node);
    EXPECT_TRUE(strayFiles({"full"}).empty());
}

TEST_F(FileWriterTest, MissingFolderIsRefusedByNameBeforeAndDuringTheWrite) {
    const fs::path path = dir_ / "no-such-folder" / "out.png";
    for (int step = 0; step < 2; ++step) {
        try {
            if (step == 0) checkWritable(path);
            else writePng(smallImage(1.0f), path);
            FAIL() << "step " << step << " accepted a missing folder";
        } catch (const WriteError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("no-such-folder"), std::string::npos) << message;
            EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
        }
    }
}

TEST_F(FileWriterTest, DirectoryIsRefused) {
    EXPECT_THROW(checkWritable(dir_), WriteError);
    try {
        writeFile(dir_, "x");
        FAIL();
    } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("Is a directory"), std::string::npos) << e.what();
    }
}

TEST_F(FileWriterTest, ProcIsRefusedBeforeTheWork) {
    if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc";
    try {
        checkWritable("/proc/x.csv");
        FAIL() << "/proc/x.csv passed the check";
    } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("/proc/x.csv"), std::string::npos) << e.what();
    }
}

TEST_F(FileWriterTest, ReadOnlyFolderIsRefusedWithTheReason) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    const fs::path path = dir_ / "out.txt";
    writeRaw(path, "kept");
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    try {
        writeFile(path, "new");
        FAIL();
    } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
    }
    EXPECT_THROW(checkWritable(path), WriteError);
    EXPECT_EQ(readFileText(path), "kept");
}

// RLIMIT_FSIZE cuts the write short with EFBIG (SIGXFSZ is ignored by the writer). In a child, so
// the limit does not touch the test process.
TEST_F(FileWriterTest, FileSizeLimitFailsWithEfbigAndLeavesTheOldFileAndNoTemporary) {
    const fs::path path = dir_ / "big.bin";
    writeRaw(path, "the old contents");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        rlimit limit{};
        limit.rlim_cur = limit.rlim_max = 4096;
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(10);
        try {
            writeFile(path, std::string(1 << 20, 'x'));
            ::_exit(11);  // the write went through: wrong
        } catch (const WriteError& e) {
            ::_exit(std::string(e.what()).find("File too large") != std::string::npos ? 0 : 12);
        }
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "the child died (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << ")";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "10: setrlimit failed, 11: the write succeeded, 12: not EFBIG";
    EXPECT_EQ(readFileText(path), "the old contents");
    EXPECT_TRUE(strayFiles({"big.bin"}).empty());
}

TEST_F(FileWriterTest, AbandonedWriterRemovesItsTemporaryAndKeepsTheOldFile) {
    const fs::path path = dir_ / "doc.json";
    writeRaw(path, "old");
    {
        FileWriter writer(path);
        writer.write("half of the new");
        EXPECT_FALSE(writer.isStream());
        EXPECT_EQ(strayFiles({"doc.json"}).size(), 1u);  // the temporary file, while writing
    }
    EXPECT_EQ(readFileText(path), "old");
    EXPECT_TRUE(strayFiles({"doc.json"}).empty());
}

TEST_F(FileWriterTest, ClaimNumberedFileNeverReusesAName) {
    writeRaw(dir_ / "shadelab-001.png", "taken");
    const fs::path first = claimNumberedFile(dir_, "shadelab", ".png");
    const fs::path second = claimNumberedFile(dir_, "shadelab", ".png");
    EXPECT_EQ(first.filename(), "shadelab-002.png");
    EXPECT_EQ(second.filename(), "shadelab-003.png");
    EXPECT_EQ(readFileText(dir_ / "shadelab-001.png"), "taken");
    EXPECT_THROW(claimNumberedFile(dir_ / "missing", "shadelab", ".png"), WriteError);
}

TEST(FileWriterPaths, DashIsStandardOutput) {
    EXPECT_TRUE(isStdoutPath("-"));
    EXPECT_FALSE(isStdoutPath("./-"));
    EXPECT_EQ(describePath("-"), "standard output");
    EXPECT_NO_THROW(checkWritable("-"));
}

}  // namespace
}  // namespace shadelab
