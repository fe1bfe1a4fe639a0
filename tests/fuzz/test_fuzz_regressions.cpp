// Replays every input in tests/fuzz/corpus_regressions/ through parsePreset. Each file is
// something the preset fuzzer (tests/fuzz/fuzz_preset.cpp) found or a hand-made hostile input kept
// beside them; each must either load — and then save and load back to the same scene — or be
// refused with a PresetError whose message is non-empty and names where the problem is. Anything
// else (another exception, a crash, a sanitizer report under the asan preset) fails. The examples
// are replayed too: the fuzzer starts from them, and every one of them must load.
#include "shadelab/preset.h"

#include "file_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using shadelab::testing::readFileText;

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& extension = {}) {
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        if (entry.path().filename().string().front() == '.') continue;  // README-like dot files
        if (!extension.empty() && entry.path().extension() != extension) continue;
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

enum class Outcome { Loaded, Refused };

// What the fuzz target checks, as a test: load, or a PresetError with a message.
Outcome replay(const std::string& text, const std::string& name) {
    try {
        // The fuzz target's base folder: a relative OBJ path resolves there and is then not found.
        const LoadedPreset loaded = parsePreset(text, "/nonexistent-fuzz-dir", name);
        const LoadedPreset again = parsePreset(presetToJson(loaded.scene), "/nonexistent-fuzz-dir", name);
        EXPECT_TRUE(again.scene == loaded.scene) << name << ": save(load(x)) does not load back to the same scene";
        return Outcome::Loaded;
    } catch (const PresetError& e) {
        const std::string message = e.what();
        EXPECT_FALSE(message.empty()) << name;
        // "<source>: <field path>: <what is wrong>" (preset.h): the source prefix and at least one
        // more part, so the message says where.
        EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << name << ": " << message;
        EXPECT_GT(message.size(), name.size() + 2) << name << ": " << message;
        return Outcome::Refused;
    }
}

TEST(FuzzRegressions, EveryCorpusFileLoadsOrIsRefusedWithAMessage) {
    const std::vector<fs::path> files = filesIn(SHADELAB_FUZZ_REGRESSIONS_DIR);
    ASSERT_FALSE(files.empty()) << "no regression inputs in " << SHADELAB_FUZZ_REGRESSIONS_DIR;
    int loaded = 0, refused = 0;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        (replay(readFileText(file), file.filename().string()) == Outcome::Loaded ? loaded : refused)++;
    }
    std::printf("[fuzz-regressions] %zu inputs: %d loaded, %d refused with a message\n", files.size(), loaded, refused);
    EXPECT_EQ(loaded + refused, static_cast<int>(files.size()));
}

TEST(FuzzRegressions, EverySeedExampleLoads) {
    const std::vector<fs::path> examples = filesIn(SHADELAB_EXAMPLES_DIR, ".json");
    ASSERT_GE(examples.size(), 5u);
    for (const fs::path& example : examples) {
        // The examples' OBJ paths are relative to examples/, so parse them with that base.
        const std::string text = readFileText(example);
        EXPECT_NO_THROW(parsePreset(text, example.parent_path(), example.filename().string())) << example;
    }
}

}  // namespace
}  // namespace shadelab
