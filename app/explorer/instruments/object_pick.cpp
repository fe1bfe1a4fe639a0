#include "object_pick.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace shadelab::app {

namespace {

// The object id + 1 stored at a pixel (0: background). Ids are exact in float (DebugImages).
long long storedId(const Image& ids, int x, int y) { return std::llround(ids.at(x, y).y); }

}  // namespace

bool isClick(double press_x, double press_y, double release_x, double release_y) {
    return std::abs(release_x - press_x) <= kClickSlop && std::abs(release_y - press_y) <= kClickSlop;
}

void ClickTracker::released(double x, double y) {
    if (press_ && isClick((*press_)[0], (*press_)[1], x, y)) click_ = press_;
    press_.reset();
}

std::optional<ClickTracker::Point> ClickTracker::takeClick() { return std::exchange(click_, std::nullopt); }

std::optional<std::size_t> objectAtPixel(const Image& ids, int x, int y) {
    if (x < 0 || y < 0 || x >= ids.width || y >= ids.height) return std::nullopt;
    if (ids.pixels.size() != static_cast<std::size_t>(ids.width) * static_cast<std::size_t>(ids.height)) return std::nullopt;
    const long long id = storedId(ids, x, y);
    if (id <= 0) return std::nullopt;
    return static_cast<std::size_t>(id - 1);
}

std::vector<PixelRun> outlineRuns(const Image& ids, std::size_t object, int width) {
    std::vector<PixelRun> runs;
    const int w = ids.width, h = ids.height;
    if (w <= 0 || h <= 0 || ids.pixels.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) return runs;
    const int reach = std::max(1, width);
    const long long wanted = static_cast<long long>(object) + 1;
    // Covered pixels first, so the neighbourhood test reads a byte per pixel.
    std::vector<unsigned char> covered(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) covered[static_cast<std::size_t>(y) * w + x] = storedId(ids, x, y) == wanted ? 1 : 0;
    const auto inside = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < w && y < h && covered[static_cast<std::size_t>(y) * w + x] != 0;
    };
    const auto onOutline = [&](int x, int y) {
        if (!inside(x, y)) return false;
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx)
                if (!inside(x + dx, y + dy)) return true;
        return false;
    };
    for (int y = 0; y < h; ++y) {
        int x = 0;
        while (x < w) {
            if (!onOutline(x, y)) {
                ++x;
                continue;
            }
            const int start = x;
            while (x < w && onOutline(x, y)) ++x;
            runs.push_back(PixelRun{start, y, x - start});
        }
    }
    return runs;
}

}  // namespace shadelab::app
