// gif_writer.h — animated GIFs of rendered frames (giflib), for slides.
//
// Contract:
//  * Frames are added one at a time and kept as 8-bit RGB (clamped and rounded as writePng does, the
//    sRGB curve applied when asked), so a long animation holds 3 bytes per pixel, not a float image.
//  * finish() picks ONE palette of at most 256 colours for all frames (a median cut at full 8-bit
//    precision over the pixels of every frame, subsampled evenly to at most kGifPaletteSamples
//    pixels; exact when the frames hold 256 colours or fewer), so colours do not flicker from frame to
//    frame, and maps each pixel to its nearest palette colour (no dithering: a smooth highlight stays
//    a fine ramp of palette steps rather than noise). It writes the GIF89a
//    through the one file writer (file_writer.h), looping forever (NETSCAPE2.0), each frame shown for
//    `delay_cs` hundredths of a second.
//  * finish() returns the palette's error against the 8-bit frames, so callers can state it.
//  * Every frame must have the first frame's size. Throws ImageError (frames) or WriteError (the file).
#pragma once

#include "shadelab/image.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace shadelab {

inline constexpr std::size_t kGifPaletteSamples = std::size_t(1) << 22;

struct GifError8 {
    int max_abs = 0;      // largest |GIF - 8-bit frame| over every channel of every pixel, in levels
    double rmse = 0.0;    // in levels
};

class GifWriter {
public:
    explicit GifWriter(int delay_cs = 4, bool srgb = false);

    void addFrame(const Image& frame);
    std::size_t frameCount() const { return frames_.size(); }
    GifError8 finish(const std::filesystem::path& path);

private:
    int delay_cs_;
    bool srgb_;
    int width_ = 0, height_ = 0;
    std::vector<std::vector<std::uint8_t>> frames_;  // RGB, top row first
};

}  // namespace shadelab
