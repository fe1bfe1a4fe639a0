// Killing the process during a write: a forked child writes two large versions of one file in turn,
// over and over, and is SIGKILLed at a random moment — many times. After every kill the file must be
// one of the two complete versions, byte for byte, and read back to that content: the file writer
// (temporary file + fsync + rename, file_writer.h) never lets a partial file replace it. Temporary
// files a kill leaves behind ("<name>.tmp-XXXX") are allowed, but only those. Run for a preset save
// and for a PNG write.
#include "shadelab/image.h"
#include "shadelab/preset.h"

#include "file_text.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include <csignal>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// A scene whose preset is about 256 KB, so one save takes long enough to be interrupted in the middle
// (the name carries most of the bytes; every light is different so the versions differ throughout).
Scene largeScene(char tag, std::size_t name_bytes) {
    Scene scene = defaultScene();
    scene.name = std::string(name_bytes, tag);
    scene.lights.clear();
    for (int i = 0; i < 16; ++i) {
        Light light;
        light.type = static_cast<LightType>(i % 3);
        light.position = {i * 0.25 + (tag == 'a' ? 0.0 : 0.125), 1.0 + i, -2.0};
        light.direction = {0.1 * i - 0.7, -1.0, tag == 'a' ? -0.5 : -0.25};
        light.color = {0.05 * i, tag == 'a' ? 0.3 : 0.6, 0.9};
        light.attenuation = {1.0, 0.01 * i, tag == 'a' ? 0.002 : 0.004};
        scene.lights.push_back(light);
    }
    return scene;
}

using shadelab::testing::readFileText;

class SaveKill : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadelab-save-kill-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    fs::path dir_;
};

// Two versions of one file, and how a child writes each.
struct Versions {
    std::string name;                     // the file's name in the test folder
    std::string bytes_a, bytes_b;         // what each version's file holds
    std::function<void(bool a)> write;    // writes version A (true) or B (false) to the file
    std::function<void(bool a)> check;    // reads the file back as version A or B and checks it
};

void killWhileWriting(const fs::path& dir_, const Versions& versions) {
    const std::string& text_a = versions.bytes_a;
    const std::string& text_b = versions.bytes_b;
    ASSERT_NE(text_a, text_b);
    const fs::path path = dir_ / versions.name;
    const std::string temporary_prefix = versions.name + ".tmp-";
    versions.write(true);

    // How long one save takes here, to spread the kills over whole save cycles.
    const auto start = std::chrono::steady_clock::now();
    versions.write(false);
    versions.write(true);
    const double save_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / 2.0;

    std::mt19937_64 random(20261213);
    // At least kKills kills, and more (up to kMaxKills) until kMinMidWrite of them have landed inside a
    // write: on a loaded machine a save can finish between the look for its temporary file and the
    // kill, so a fixed count would sometimes test too few interrupted writes.
    constexpr int kKills = 40;
    constexpr int kMinMidWrite = 10;
    constexpr int kMaxKills = 400;
    int left_temporary = 0;  // kills that interrupted a save after its temporary file existed
    int saw_a = 0, saw_b = 0;
    int kills = 0;
    for (int kill = 0; kill < kMaxKills && (kill < kKills || left_temporary < kMinMidWrite); ++kill, ++kills) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0) << "fork failed";
        if (child == 0) {
            // The child: save the two versions in turn until killed, starting with B for two kills,
            // then with A for two (so the kills aimed at the first write interrupt both versions).
            // Only async-signal-safe exits on error.
            const bool b_first = (kill / 2) % 2 == 0;
            try {
                for (;;) {
                    versions.write(!b_first);
                    versions.write(b_first);
                }
            } catch (...) {
                ::_exit(3);
            }
        }
        if (kill % 2 == 0) {
            // Anywhere in 0.2 .. 4 save durations: mostly inside a save, at any of its stages
            // (serialising, validating, writing, syncing, renaming) or between two saves.
            const double delay_us = std::uniform_real_distribution<double>(0.2, 4.0)(random) * save_us;
            std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(delay_us)));
        } else {
            // While the bytes are being written: wait for the temporary file to appear, then kill
            // within the next 0 .. 2 ms (writing and syncing a few MB takes longer than that). The
            // poll sleeps between looks so that it does not take a core from the child: on a loaded
            // 2-core machine under AddressSanitizer (a save takes ~0.4 s there) a busy loop starved
            // it for over 10 s. The limit is generous for the same reason; a save that has not
            // started its temporary file in 60 s is a hang, not slowness.
            const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
            bool writing = false;
            while (!writing && std::chrono::steady_clock::now() < give_up) {
                std::error_code error;
                for (const fs::directory_entry& entry : fs::directory_iterator(dir_, error))
                    writing |= entry.path().filename().string().rfind(temporary_prefix, 0) == 0;
                if (!writing) std::this_thread::sleep_for(std::chrono::microseconds(200));
            }
            EXPECT_TRUE(writing) << "kill " << kill << ": no temporary file appeared within 60 s";
            std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 2000)(random)));
        }
        ASSERT_EQ(::kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the child ended by itself (status " << status << "): a save failed";

        // The file is one complete version, byte for byte, and loads back to it.
        const std::string text = readFileText(path);
        const bool is_a = text == text_a, is_b = text == text_b;
        ASSERT_TRUE(is_a || is_b) << "kill " << kill << ": " << versions.name << " is neither version ("
                                  << text.size() << " bytes, the versions have " << text_a.size() << ")";
        saw_a += is_a;
        saw_b += is_b;
        versions.check(is_a);

        // Nothing else in the folder but temporary files of interrupted saves; remove them so the
        // next kill's count is its own.
        for (const fs::directory_entry& entry : fs::directory_iterator(dir_)) {
            if (entry.path() == path) continue;
            const std::string name = entry.path().filename().string();
            ASSERT_EQ(name.rfind(temporary_prefix, 0), 0u) << "unexpected file " << name;
            ++left_temporary;
            fs::remove(entry.path());
        }
    }
    std::printf("[stress] kill mid-write, %s: %d kills (one write of %zu bytes takes %.1f ms); %d left a "
                "temporary file (killed mid-write); the file was version A %d times, B %d times\n",
                versions.name.c_str(), kills, text_a.size(), save_us / 1000.0, left_temporary, saw_a, saw_b);
    // The kills really landed inside saves (at least the ones aimed at the write), and both versions
    // were seen (the child did save).
    EXPECT_GE(left_temporary, kMinMidWrite);
    EXPECT_GT(saw_a, 0);
    EXPECT_GT(saw_b, 0);
}

TEST_F(SaveKill, KilledMidSaveLeavesThePreviousPresetIntact) {
    const Scene version_a = largeScene('a', 256u << 10);
    const Scene version_b = largeScene('b', 256u << 10);
    const fs::path path = dir_ / "scene.json";
    Versions versions;
    versions.name = "scene.json";
    versions.bytes_a = presetToJson(version_a);
    versions.bytes_b = presetToJson(version_b);
    versions.write = [&](bool a) { savePreset(a ? version_a : version_b, path); };
    versions.check = [&](bool a) { EXPECT_TRUE(loadPreset(path).scene == (a ? version_a : version_b)); };
    killWhileWriting(dir_, versions);
}

// Noise, so that the PNG is large (about 3 MB) and the two versions differ everywhere.
Image noiseImage(std::uint64_t seed) {
    Image image;
    image.width = 1024;
    image.height = 768;
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
    for (glm::vec4& p : image.pixels) p = {value(random), value(random), value(random), 1.0f};
    return image;
}

TEST_F(SaveKill, KilledMidPngWriteLeavesThePreviousImageIntact) {
    const Image image_a = noiseImage(1), image_b = noiseImage(2);
    const fs::path path = dir_ / "render.png";
    Versions versions;
    versions.name = "render.png";
    versions.bytes_a = encodeImage(image_a, ImageFormat::Png);
    versions.bytes_b = encodeImage(image_b, ImageFormat::Png);
    versions.write = [&](bool a) { writePng(a ? image_a : image_b, path); };
    versions.check = [&](bool a) {
        const Image read = readPng(path);
        const Image& expected = a ? image_a : image_b;
        ASSERT_EQ(read.pixels.size(), expected.pixels.size());
        EXPECT_NEAR(read.pixels[12345].g, expected.pixels[12345].g, 0.5f / 255.0f + 1e-6f);
    };
    killWhileWriting(dir_, versions);
}

}  // namespace
}  // namespace shadelab
