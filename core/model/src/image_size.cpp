#include "shadelab/image_size.h"

#include <charconv>

namespace shadelab {

namespace {

// Whole digits only: std::from_chars would accept a leading '-', and a sign has no place in a size.
std::optional<int> readSide(std::string_view digits) {
    if (digits.empty() || digits.size() > 9) return std::nullopt;
    for (const char c : digits) {
        if (c < '0' || c > '9') return std::nullopt;
    }
    int value = 0;
    std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return value;
}

}  // namespace

std::string checkImageSize(int width, int height) {
    if (width < kMinImageSide || height < kMinImageSide || width > kMaxImageSide || height > kMaxImageSide) {
        return "width and height must be in [" + std::to_string(kMinImageSide) + ", " +
               std::to_string(kMaxImageSide) + "], got " + std::to_string(width) + " x " + std::to_string(height);
    }
    return {};
}

std::optional<ImageSize> parseImageSize(std::string_view text, std::string* error) {
    const auto fail = [&](const std::string& why) -> std::optional<ImageSize> {
        if (error) *error = why;
        return std::nullopt;
    };
    const std::size_t x = text.find_first_of("xX");
    const std::optional<int> width = x == std::string_view::npos ? std::nullopt : readSide(text.substr(0, x));
    const std::optional<int> height = x == std::string_view::npos ? std::nullopt : readSide(text.substr(x + 1));
    if (!width || !height) {
        return fail("expected WxH with whole numbers, e.g. 1280x720, got \"" + std::string(text) + "\"");
    }
    if (std::string problem = checkImageSize(*width, *height); !problem.empty()) return fail(problem);
    return ImageSize{*width, *height};
}

}  // namespace shadelab
