// text_raster.h — draws lines of text into an Image with a TrueType font (stb_truetype), for the
// labels of contact sheets (contact_sheet.h).
//
// Contract:
//  * Units are pixels. `pixel_height` is the font's full height from its ascender to its descender
//    (stbtt_ScaleForPixelHeight), so 18 px text is about 13 px from the top of an "H" to the baseline.
//  * Text is UTF-8 and one line (a '\n' is drawn as the font's missing-glyph box, not as a line break).
//    Invalid UTF-8 throws TextRasterError naming the byte offset; it is never replaced silently.
//  * Glyphs are anti-aliased: each pixel's coverage c in [0,1] blends the text colour over the image,
//    out = (1-c)·in + c·colour per RGB channel, in the image's own (linear) values; alpha is untouched.
//    Pixels outside the image are clipped, so text may run off any edge.
//  * Glyphs are placed at sub-pixel x positions with the font's kerning, so measureText's width is the
//    width drawText covers (to within one pixel of anti-aliasing).
#pragma once

#include "shadelab/image.h"

#include <glm/vec3.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string_view>

namespace shadelab {

// Font sizes outside (0, kMaxTextPixelHeight] are refused with std::invalid_argument.
inline constexpr float kMaxTextPixelHeight = 512.0f;

class TextRasterError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The extent of one line of text at a given size, in whole pixels (rounded outwards).
struct TextMetrics {
    int width = 0;        // horizontal advance of the whole line, including the last glyph's advance
    int ascent = 0;       // baseline to the top of the line box (the font's ascender)
    int descent = 0;      // baseline to the bottom of the line box (positive, the font's descender)
    int line_height = 0;  // ascent + descent: the height drawText's line box occupies
};

class Font {
public:
    // Reads a .ttf file (the first face of a .ttc). Throws TextRasterError naming the path when the
    // file is missing, unreadable, larger than 64 MiB, or not a TrueType/OpenType font.
    static Font fromFile(const std::filesystem::path& path);
    // The label font: DejaVu Sans as uiFontPath() finds it (font_lookup.h). When it is missing the
    // message names the Debian package to install (fonts-dejavu-core).
    static Font loadDefault();

    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    const std::filesystem::path& path() const;

    TextMetrics measureText(std::string_view utf8, float pixel_height) const;
    // Draws one line whose line box has its top-left corner at (x, y_top) in image pixels (row 0 is
    // the top of the image, as Image stores it). Returns the metrics of the line drawn.
    TextMetrics drawText(Image& target, int x, int y_top, std::string_view utf8, float pixel_height,
                         const glm::vec3& color) const;

    struct Impl;

private:
    explicit Font(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace shadelab
