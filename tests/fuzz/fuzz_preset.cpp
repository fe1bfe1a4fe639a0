// libFuzzer target for the preset loader. Any input must either load or be refused with a
// PresetError whose message names a field; anything else (a crash, another exception type, a sanitizer
// report, an empty message) is a finding. Found inputs go into tests/fuzz/corpus_regressions/, which
// the regression test replays on every CI run.
#include "shadelab/preset.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::LoadedPreset loaded = shadelab::parsePreset(text, "/nonexistent-fuzz-dir", "fuzz");
        // A loaded scene must serialise and load back to the same scene.
        const shadelab::LoadedPreset again = shadelab::parsePreset(shadelab::presetToJson(loaded.scene),
                                                                   "/nonexistent-fuzz-dir", "fuzz");
        if (!(again.scene == loaded.scene)) std::abort();
    } catch (const shadelab::PresetError& e) {
        // "<source>: <field path>: <what is wrong>" (preset.h): never empty, always saying where.
        const std::string message = e.what();
        if (message.rfind("fuzz: ", 0) != 0 || message.size() <= 6) std::abort();
    }
    return 0;
}
