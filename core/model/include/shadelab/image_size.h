// image_size.h — image and window sizes: the one range and the one "WxH" parser.
//
// Contract: a size is valid when both sides are whole numbers in [kMinImageSide, kMaxImageSide]
// pixels. 16384 is the largest texture and framebuffer side GL 4.5 implementations commonly give
// (llvmpipe's GL_MAX_TEXTURE_SIZE); an RGBA32F image of 16384 x 16384 is 4 GiB, so the renderer may
// still refuse one for memory, with its own message. Every place that takes a size (shadelab-render
// --size, the explorer's --size, the custom screenshot size) uses this range and this parser.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

inline constexpr int kMinImageSide = 1;
inline constexpr int kMaxImageSide = 16384;

struct ImageSize {
    int width = 0;
    int height = 0;
    bool operator==(const ImageSize&) const = default;
};

// Empty when the size is valid; otherwise why not ("width and height must be in [1, 16384], got 0 x 5").
std::string checkImageSize(int width, int height);

// "WxH" (or "WXH"), e.g. "1280x720". No sign, no spaces, no trailing characters. On failure returns
// nullopt and, when `error` is given, sets it to the reason, quoting the text.
std::optional<ImageSize> parseImageSize(std::string_view text, std::string* error = nullptr);

}  // namespace shadelab
