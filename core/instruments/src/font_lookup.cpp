#include "shadelab/font_lookup.h"

// The web build has no fontconfig: its page preloads fonts-dejavu-core's file at Debian's fixed path
// into the virtual file system (docs/web.md), where the fixed-path lookup below finds it.
#if !defined(__EMSCRIPTEN__)
#include <fontconfig/fontconfig.h>
#endif

#include <array>
#include <memory>
#include <system_error>

namespace fs = std::filesystem;

namespace shadelab {

namespace {

constexpr std::array<const char*, 2> kFixedDejaVuPaths{
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};

bool isRegularFile(const fs::path& path) {
    std::error_code error;
    return fs::is_regular_file(path, error);
}

#if !defined(__EMSCRIPTEN__)
// fontconfig's best match for "family:style=Book" (DejaVu's regular face is "Book"), kept only when
// the match's family is the one asked for and it is not bold or slanted.
std::optional<fs::path> askFontconfig(std::string_view family) {
    // FcInitLoadConfigAndFonts builds a private configuration, so the lookup neither depends on nor
    // disturbs a process-wide one (ImGui, GLFW and Mesa do not use fontconfig, but a test might).
    std::unique_ptr<FcConfig, decltype(&FcConfigDestroy)> config(FcInitLoadConfigAndFonts(), &FcConfigDestroy);
    if (!config) return std::nullopt;
    std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> pattern(FcPatternCreate(), &FcPatternDestroy);
    if (!pattern) return std::nullopt;
    const std::string name(family);
    FcPatternAddString(pattern.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(name.c_str()));
    FcPatternAddInteger(pattern.get(), FC_WEIGHT, FC_WEIGHT_REGULAR);
    FcPatternAddInteger(pattern.get(), FC_SLANT, FC_SLANT_ROMAN);
    FcConfigSubstitute(config.get(), pattern.get(), FcMatchPattern);
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    std::unique_ptr<FcPattern, decltype(&FcPatternDestroy)> match(FcFontMatch(config.get(), pattern.get(), &result),
                                                                  &FcPatternDestroy);
    if (!match || result != FcResultMatch) return std::nullopt;
    FcChar8* matched_family = nullptr;
    FcChar8* file = nullptr;
    int weight = FC_WEIGHT_REGULAR;
    int slant = FC_SLANT_ROMAN;
    if (FcPatternGetString(match.get(), FC_FAMILY, 0, &matched_family) != FcResultMatch ||
        FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch) {
        return std::nullopt;
    }
    FcPatternGetInteger(match.get(), FC_WEIGHT, 0, &weight);
    FcPatternGetInteger(match.get(), FC_SLANT, 0, &slant);
    if (name != reinterpret_cast<const char*>(matched_family)) return std::nullopt;  // a substitute
    if (weight != FC_WEIGHT_REGULAR || slant != FC_SLANT_ROMAN) return std::nullopt;
    fs::path path(reinterpret_cast<const char*>(file));
    if (!isRegularFile(path)) return std::nullopt;
    return path;
}
#else
std::optional<fs::path> askFontconfig(std::string_view) { return std::nullopt; }
#endif

}  // namespace

std::optional<FontLocation> findFont(std::string_view family) {
    if (std::optional<fs::path> path = askFontconfig(family)) return FontLocation{*path, "fontconfig"};
    if (family == kUiFontFamily) {
        for (const char* fixed : kFixedDejaVuPaths) {
            if (isRegularFile(fixed)) return FontLocation{fixed, "fixed path"};
        }
    }
    return std::nullopt;
}

fs::path uiFontPath(std::string* problem) {
    if (std::optional<FontLocation> found = findFont(kUiFontFamily)) return found->path;
    if (problem) {
        *problem = std::string("the font ") + std::string(kUiFontFamily) +
                   " was not found (neither fontconfig nor " + kFixedDejaVuPaths[0] +
                   " has it): install the Debian package " + kUiFontPackage;
    }
    return {};
}

}  // namespace shadelab
