// text_raster.cpp — TrueType text into float images with stb_truetype.
//
// libstb-dev ships stb_truetype compiled into libstb.so (its stbtt_* symbols are exported), so this
// file includes only the declarations; defining STB_TRUETYPE_IMPLEMENTATION here would duplicate them.
#include "shadelab/text_raster.h"

#include "shadelab/font_lookup.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

namespace shadelab {

struct Font::Impl {
    std::filesystem::path path;
    std::vector<unsigned char> bytes;  // stbtt_fontinfo points into these, so they live as long as it
    stbtt_fontinfo info{};
    int ascent = 0;   // font units, positive up
    int descent = 0;  // font units, negative below the baseline
};

namespace {

namespace fs = std::filesystem;

// Font files are small (DejaVuSans is 740 KB); anything far larger is not a font we want to map.
constexpr std::uintmax_t kMaxFontFileBytes = 64u * 1024u * 1024u;

std::uint32_t readBigEndian32(const std::vector<unsigned char>& bytes, std::size_t at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
           (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
}

// stb_truetype trusts the offsets inside the file and reads past the end of a truncated one. Check the
// table directory of the face at `offset` before handing the bytes over: every table must lie inside
// the file.
bool tableDirectoryFits(const std::vector<unsigned char>& bytes, std::size_t offset) {
    if (offset + 12 > bytes.size()) return false;
    const std::size_t tables = (std::size_t{bytes[offset + 4]} << 8) | bytes[offset + 5];
    if (tables == 0 || offset + 12 + 16 * tables > bytes.size()) return false;
    for (std::size_t i = 0; i < tables; ++i) {
        const std::size_t record = offset + 12 + 16 * i;
        const std::uint64_t table_offset = readBigEndian32(bytes, record + 8);
        const std::uint64_t table_length = readBigEndian32(bytes, record + 12);
        if (table_offset + table_length > bytes.size()) return false;
    }
    return true;
}

std::vector<unsigned char> readFontFile(const fs::path& path) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (!fs::exists(status)) throw TextRasterError("font " + path.string() + ": file not found");
    if (fs::is_directory(status)) throw TextRasterError("font " + path.string() + ": is a directory, not a font file");
    const std::uintmax_t size = fs::file_size(path, error);
    if (error) throw TextRasterError("font " + path.string() + ": cannot read its size: " + error.message());
    if (size > kMaxFontFileBytes) {
        throw TextRasterError("font " + path.string() + ": " + std::to_string(size) + " bytes is over the limit of " +
                              std::to_string(kMaxFontFileBytes) + " bytes");
    }
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw TextRasterError("font " + path.string() + ": cannot open: " + std::strerror(errno));
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    const std::size_t read = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), file);
    const bool failed = std::ferror(file) != 0;
    std::fclose(file);
    if (failed || read != bytes.size()) throw TextRasterError("font " + path.string() + ": read error");
    return bytes;
}

// Decodes strict UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
std::vector<int> decodeUtf8(std::string_view text) {
    std::vector<int> codepoints;
    codepoints.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const auto lead = static_cast<unsigned char>(text[i]);
        int length = 0;
        std::uint32_t codepoint = 0;
        if (lead < 0x80) {
            length = 1;
            codepoint = lead;
        } else if (lead >= 0xC2 && lead <= 0xDF) {
            length = 2;
            codepoint = lead & 0x1Fu;
        } else if (lead >= 0xE0 && lead <= 0xEF) {
            length = 3;
            codepoint = lead & 0x0Fu;
        } else if (lead >= 0xF0 && lead <= 0xF4) {
            length = 4;
            codepoint = lead & 0x07u;
        } else {
            throw TextRasterError("text is not valid UTF-8: unexpected byte 0x" +
                                  std::string(1, "0123456789abcdef"[lead >> 4]) +
                                  std::string(1, "0123456789abcdef"[lead & 15]) + " at offset " + std::to_string(i));
        }
        if (i + static_cast<std::size_t>(length) > text.size()) {
            throw TextRasterError("text is not valid UTF-8: truncated sequence at offset " + std::to_string(i));
        }
        for (int k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
            if ((next & 0xC0u) != 0x80u) {
                throw TextRasterError("text is not valid UTF-8: bad continuation byte at offset " +
                                      std::to_string(i + static_cast<std::size_t>(k)));
            }
            codepoint = (codepoint << 6) | (next & 0x3Fu);
        }
        const bool overlong = (length == 3 && codepoint < 0x800) || (length == 4 && codepoint < 0x10000);
        if (overlong || (codepoint >= 0xD800 && codepoint <= 0xDFFF) || codepoint > 0x10FFFF) {
            throw TextRasterError("text is not valid UTF-8: invalid code point at offset " + std::to_string(i));
        }
        codepoints.push_back(static_cast<int>(codepoint));
        i += static_cast<std::size_t>(length);
    }
    return codepoints;
}

void checkPixelHeight(float pixel_height) {
    if (!(pixel_height > 0.0f && pixel_height <= kMaxTextPixelHeight)) {
        throw std::invalid_argument("text size must be in (0, " + std::to_string(static_cast<int>(kMaxTextPixelHeight)) +
                                    "] pixels, got " + std::to_string(pixel_height));
    }
}

// Lays out the line and calls place(glyph, pen_x) for each glyph, pen_x in pixels from the line's
// start. Returns the pen position after the last advance.
template <typename Place>
float layOutLine(const stbtt_fontinfo& info, const std::vector<int>& codepoints, float scale, Place&& place) {
    float pen = 0.0f;
    int previous_glyph = 0;
    for (const int codepoint : codepoints) {
        const int glyph = stbtt_FindGlyphIndex(&info, codepoint);  // 0: the font's missing-glyph box
        if (previous_glyph != 0) pen += scale * static_cast<float>(stbtt_GetGlyphKernAdvance(&info, previous_glyph, glyph));
        place(glyph, pen);
        int advance = 0, left_bearing = 0;
        stbtt_GetGlyphHMetrics(&info, glyph, &advance, &left_bearing);
        pen += scale * static_cast<float>(advance);
        previous_glyph = glyph;
    }
    return pen;
}

TextMetrics metricsOf(const Font::Impl& font, float scale, float pen_end) {
    TextMetrics metrics;
    metrics.width = static_cast<int>(std::ceil(pen_end));
    metrics.ascent = static_cast<int>(std::ceil(static_cast<float>(font.ascent) * scale));
    metrics.descent = static_cast<int>(std::ceil(static_cast<float>(-font.descent) * scale));
    metrics.line_height = metrics.ascent + metrics.descent;
    return metrics;
}

}  // namespace

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

Font Font::fromFile(const std::filesystem::path& path) {
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    impl->bytes = readFontFile(path);
    const int offset = impl->bytes.size() < 12 ? -1 : stbtt_GetFontOffsetForIndex(impl->bytes.data(), 0);
    if (offset < 0 || !tableDirectoryFits(impl->bytes, static_cast<std::size_t>(offset)) ||
        stbtt_InitFont(&impl->info, impl->bytes.data(), offset) == 0) {
        throw TextRasterError("font " + path.string() + ": not a TrueType/OpenType font (or a damaged one)");
    }
    int line_gap = 0;
    stbtt_GetFontVMetrics(&impl->info, &impl->ascent, &impl->descent, &line_gap);
    if (impl->ascent - impl->descent <= 0) {
        throw TextRasterError("font " + path.string() + ": its ascender and descender give no line height");
    }
    return Font(std::move(impl));
}

Font Font::loadDefault() {
    std::string problem;
    const fs::path path = uiFontPath(&problem);
    if (path.empty()) throw TextRasterError("label font: " + problem + ", or give another TrueType font");
    return fromFile(path);
}

const std::filesystem::path& Font::path() const { return impl_->path; }

TextMetrics Font::measureText(std::string_view utf8, float pixel_height) const {
    checkPixelHeight(pixel_height);
    const std::vector<int> codepoints = decodeUtf8(utf8);
    const float scale = stbtt_ScaleForPixelHeight(&impl_->info, pixel_height);
    const float pen_end = layOutLine(impl_->info, codepoints, scale, [](int, float) {});
    return metricsOf(*impl_, scale, pen_end);
}

TextMetrics Font::drawText(Image& target, int x, int y_top, std::string_view utf8, float pixel_height,
                           const glm::vec3& color) const {
    checkPixelHeight(pixel_height);
    if (target.width < 0 || target.height < 0 ||
        target.pixels.size() != static_cast<std::size_t>(target.width) * static_cast<std::size_t>(target.height)) {
        throw std::invalid_argument("drawText: the target image's pixel count does not match its size");
    }
    const std::vector<int> codepoints = decodeUtf8(utf8);
    const stbtt_fontinfo& info = impl_->info;
    const float scale = stbtt_ScaleForPixelHeight(&info, pixel_height);
    const int baseline = y_top + static_cast<int>(std::ceil(static_cast<float>(impl_->ascent) * scale));

    std::vector<unsigned char> coverage;
    const float pen_end = layOutLine(info, codepoints, scale, [&](int glyph, float pen) {
        const float origin = static_cast<float>(x) + pen;
        const float whole = std::floor(origin);
        const float shift = origin - whole;  // sub-pixel start, so kerned text keeps its spacing
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        stbtt_GetGlyphBitmapBoxSubpixel(&info, glyph, scale, scale, shift, 0.0f, &x0, &y0, &x1, &y1);
        const int w = x1 - x0, h = y1 - y0;
        if (w <= 0 || h <= 0) return;  // a space
        coverage.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
        stbtt_MakeGlyphBitmapSubpixel(&info, coverage.data(), w, h, w, scale, scale, shift, 0.0f, glyph);
        const int left = static_cast<int>(whole) + x0;
        const int top = baseline + y0;
        for (int row = std::max(0, -top); row < h && top + row < target.height; ++row) {
            for (int column = std::max(0, -left); column < w && left + column < target.width; ++column) {
                const float c = static_cast<float>(coverage[static_cast<std::size_t>(row) * w + column]) / 255.0f;
                if (c == 0.0f) continue;
                glm::vec4& pixel = target.at(left + column, top + row);
                pixel.r += c * (color.r - pixel.r);
                pixel.g += c * (color.g - pixel.g);
                pixel.b += c * (color.b - pixel.b);
            }
        }
    });
    return metricsOf(*impl_, scale, pen_end);
}

}  // namespace shadelab
