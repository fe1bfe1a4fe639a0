// font_lookup.h — where shadelab's one typeface, DejaVu Sans, is on this machine.
//
// Contract: every text shadelab draws (contact-sheet labels, false-colour legends, the explorer's UI)
// uses DejaVu Sans, so images and screenshots look the same on every machine that has it. findFont
// asks fontconfig for the family first (so a font installed anywhere fontconfig looks is found), and
// accepts its answer only when the matched file really is that family: fontconfig always answers
// something, and a silent substitute would change every label. Where fontconfig has no such file it
// tries the fixed paths of Debian's fonts-dejavu-core and of distributions that keep TTFs in
// /usr/share/fonts/TTF. A missing font is reported with the package to install.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

inline constexpr std::string_view kUiFontFamily = "DejaVu Sans";
inline constexpr const char* kUiFontPackage = "fonts-dejavu-core";

struct FontLocation {
    std::filesystem::path path;  // a regular file that exists
    std::string source;          // "fontconfig" or "fixed path", for --info-style diagnostics
};

// The regular (not bold, not oblique) face of `family`, or nullopt when neither fontconfig nor the
// fixed paths have it. Only kUiFontFamily has fixed paths to fall back to.
std::optional<FontLocation> findFont(std::string_view family = kUiFontFamily);

// findFont(kUiFontFamily)'s path, or an empty path; `problem` then says what is missing and which
// package to install.
std::filesystem::path uiFontPath(std::string* problem = nullptr);

}  // namespace shadelab
