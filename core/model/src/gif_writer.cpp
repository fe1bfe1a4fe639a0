// gif_writer.cpp — see gif_writer.h.
#include "shadelab/gif_writer.h"

#include "shadelab/file_writer.h"

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

namespace shadelab {
namespace {

[[noreturn]] void fail(const std::string& problem) { throw ImageError("GIF: " + problem); }

int appendBytes(GifFileType* gif, const GifByteType* data, int size) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(size));
    return size;
}

// Closes the encoder on every path; EGifCloseFile also frees it.
struct GifHandle {
    GifFileType* gif = nullptr;
    ~GifHandle() {
        if (gif != nullptr) EGifCloseFile(gif, nullptr);
    }
    void check(int status, const char* step) const {
        if (status != GIF_OK) fail(std::string(step) + " failed: " + GifErrorString(gif->Error));
    }
};

// The nearest palette colour of each distinct pixel colour, found once.
class NearestColour {
public:
    NearestColour(const ColorMapObject& map, int used) : map_(map), used_(used) {}
    GifByteType operator()(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        const std::uint32_t key = (std::uint32_t(r) << 16) | (std::uint32_t(g) << 8) | b;
        const auto found = cache_.find(key);
        if (found != cache_.end()) return found->second;
        int best = 0;
        int best_distance = std::numeric_limits<int>::max();
        for (int i = 0; i < used_; ++i) {
            const GifColorType& c = map_.Colors[i];
            const int dr = c.Red - r, dg = c.Green - g, db = c.Blue - b;
            const int distance = dr * dr + dg * dg + db * db;
            if (distance < best_distance) {
                best_distance = distance;
                best = i;
            }
        }
        cache_.emplace(key, static_cast<GifByteType>(best));
        return static_cast<GifByteType>(best);
    }

private:
    const ColorMapObject& map_;
    int used_;
    std::unordered_map<std::uint32_t, GifByteType> cache_;
};

// Median cut at full 8-bit precision over the colours of the sample, weighted by how often each
// occurs. giflib's GifQuantizeBuffer first rounds every channel to 5 bits, which turns a smooth
// highlight into bands 8 levels apart; a render is mostly a few smooth ramps, which 256 boxes cut at
// 8 bits follow closely. With 256 or fewer distinct colours the palette is exact.
std::vector<GifColorType> medianCut(const std::unordered_map<std::uint32_t, std::uint32_t>& histogram) {
    struct Entry {
        std::array<int, 3> rgb;
        std::uint32_t count;
    };
    std::vector<Entry> entries;
    entries.reserve(histogram.size());
    for (const auto& [key, count] : histogram)
        entries.push_back({{int(key >> 16), int((key >> 8) & 0xff), int(key & 0xff)}, count});
    struct Box {
        std::size_t begin, end;  // into entries
    };
    const auto widest = [&](const Box& box, int& axis) {
        std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
        for (std::size_t i = box.begin; i < box.end; ++i)
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::min(lo[c], entries[i].rgb[c]);
                hi[c] = std::max(hi[c], entries[i].rgb[c]);
            }
        axis = 0;
        for (int c = 1; c < 3; ++c)
            if (hi[c] - lo[c] > hi[axis] - lo[axis]) axis = c;
        return hi[axis] - lo[axis];
    };
    std::vector<Box> boxes{{0, entries.size()}};
    while (boxes.size() < 256) {
        // Split the box whose widest side, weighted by its pixel count, is largest.
        double best_score = 0.0;
        std::size_t best = boxes.size();
        int best_axis = 0;
        for (std::size_t b = 0; b < boxes.size(); ++b) {
            if (boxes[b].end - boxes[b].begin < 2) continue;
            int axis = 0;
            const int width = widest(boxes[b], axis);
            double pixels = 0.0;
            for (std::size_t i = boxes[b].begin; i < boxes[b].end; ++i) pixels += entries[i].count;
            const double score = width * std::sqrt(pixels);
            if (width > 0 && score > best_score) {
                best_score = score;
                best = b;
                best_axis = axis;
            }
        }
        if (best == boxes.size()) break;  // every box holds one colour
        Box& box = boxes[best];
        const auto first = entries.begin() + static_cast<std::ptrdiff_t>(box.begin);
        const auto last = entries.begin() + static_cast<std::ptrdiff_t>(box.end);
        std::sort(first, last, [&](const Entry& a, const Entry& b) { return a.rgb[best_axis] < b.rgb[best_axis]; });
        double total = 0.0;
        for (auto it = first; it != last; ++it) total += it->count;
        double running = 0.0;
        std::size_t split = box.begin + 1;
        for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
            running += entries[i].count;
            split = i + 1;
            if (running >= total / 2.0) break;
        }
        const Box upper{split, box.end};
        box.end = split;
        boxes.push_back(upper);
    }
    std::vector<GifColorType> palette;
    for (const Box& box : boxes) {
        double sum[3] = {0, 0, 0}, weight = 0.0;
        for (std::size_t i = box.begin; i < box.end; ++i) {
            for (int c = 0; c < 3; ++c) sum[c] += double(entries[i].rgb[c]) * entries[i].count;
            weight += entries[i].count;
        }
        const auto channel = [&](int c) { return static_cast<GifByteType>(std::lround(sum[c] / weight)); };
        palette.push_back({channel(0), channel(1), channel(2)});
    }
    return palette;
}

}  // namespace

GifWriter::GifWriter(int delay_cs, bool srgb) : delay_cs_(delay_cs), srgb_(srgb) {
    if (delay_cs < 1 || delay_cs > 65535) fail("the frame delay must be in 1..65535 hundredths of a second");
}

void GifWriter::addFrame(const Image& frame) {
    if (frames_.empty()) {
        if (frame.width < 1 || frame.height < 1 || frame.width > 65535 || frame.height > 65535)
            fail("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " pixels");
        width_ = frame.width;
        height_ = frame.height;
    } else if (frame.width != width_ || frame.height != height_) {
        fail("frame " + std::to_string(frames_.size() + 1) + " is " + std::to_string(frame.width) + "x" +
             std::to_string(frame.height) + ", the first was " + std::to_string(width_) + "x" + std::to_string(height_));
    }
    ImageWriteOptions options;
    options.srgb = srgb_;
    frames_.push_back(imageToBytes(frame, options, 3));
}

GifError8 GifWriter::finish(const std::filesystem::path& path) {
    if (frames_.empty()) fail("no frames to write");
    const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
    const std::size_t total = pixels * frames_.size();

    // The palette: median cut over an even subsample of every frame's pixels.
    const std::size_t step = total > kGifPaletteSamples ? (total + kGifPaletteSamples - 1) / kGifPaletteSamples : 1;
    std::unordered_map<std::uint32_t, std::uint32_t> histogram;
    for (std::size_t i = 0; i < total; i += step) {
        const std::uint8_t* p = frames_[i / pixels].data() + (i % pixels) * 3;
        ++histogram[(std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]];
    }
    std::array<GifColorType, 256> palette{};
    const std::vector<GifColorType> cut = medianCut(histogram);
    std::copy(cut.begin(), cut.end(), palette.begin());
    // A colour map's size must be a power of two; the unused entries stay black, and the nearest-colour
    // search only looks at the used ones.
    ColorMapObject* map = GifMakeMapObject(256, palette.data());
    if (map == nullptr) fail("out of memory for the palette");

    std::string bytes;
    GifHandle handle;
    int error = 0;
    handle.gif = EGifOpen(&bytes, appendBytes, &error);
    if (handle.gif == nullptr) {
        GifFreeMapObject(map);
        fail(std::string("cannot start the encoder: ") + GifErrorString(error));
    }
    EGifSetGifVersion(handle.gif, true);
    const int screen = EGifPutScreenDesc(handle.gif, width_, height_, 8, 0, map);
    handle.check(screen, "the screen descriptor");
    // Loop forever: the NETSCAPE2.0 application extension with a loop count of 0.
    handle.check(EGifPutExtensionLeader(handle.gif, APPLICATION_EXT_FUNC_CODE), "the loop extension");
    handle.check(EGifPutExtensionBlock(handle.gif, 11, "NETSCAPE2.0"), "the loop extension");
    const unsigned char loop[3] = {1, 0, 0};
    handle.check(EGifPutExtensionBlock(handle.gif, 3, loop), "the loop extension");
    handle.check(EGifPutExtensionTrailer(handle.gif), "the loop extension");

    NearestColour nearest(*map, static_cast<int>(cut.size()));
    GifError8 measured;
    double squared = 0.0;
    std::vector<GifByteType> line(static_cast<std::size_t>(width_));
    for (const std::vector<std::uint8_t>& frame : frames_) {
        GraphicsControlBlock control{};
        control.DisposalMode = DISPOSE_DO_NOT;
        control.DelayTime = delay_cs_;
        control.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType extension[4];
        const size_t length = EGifGCBToExtension(&control, extension);
        handle.check(EGifPutExtension(handle.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension),
                     "a frame's delay");
        handle.check(EGifPutImageDesc(handle.gif, 0, 0, width_, height_, false, nullptr), "a frame's descriptor");
        for (int y = 0; y < height_; ++y) {
            for (int x = 0; x < width_; ++x) {
                const std::uint8_t* p = frame.data() + (static_cast<std::size_t>(y) * width_ + x) * 3;
                const GifByteType index = nearest(p[0], p[1], p[2]);
                line[static_cast<std::size_t>(x)] = index;
                const GifColorType& c = map->Colors[index];
                for (const int d : {c.Red - p[0], c.Green - p[1], c.Blue - p[2]}) {
                    measured.max_abs = std::max(measured.max_abs, std::abs(d));
                    squared += double(d) * d;
                }
            }
            handle.check(EGifPutLine(handle.gif, line.data(), width_), "a frame's pixels");
        }
    }
    GifFreeMapObject(map);  // EGifPutScreenDesc copied it
    const int closed = EGifCloseFile(handle.gif, &error);
    handle.gif = nullptr;
    if (closed != GIF_OK) fail(std::string("cannot finish the file: ") + GifErrorString(error));
    measured.rmse = std::sqrt(squared / (3.0 * static_cast<double>(total)));
    writeFile(path, bytes);
    return measured;
}

}  // namespace shadelab
