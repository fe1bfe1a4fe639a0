// shadelab_screenshot_check — measures the explorer's screenshots for the window tests.
//
//   window IMG VX VY VW VH   whole-window screenshot: the ImGui panel is right of the viewport
//                            rectangle (PNG pixels, top-left origin) and the object in the viewport is lit
//   differ A B MIN_FRACTION  at least MIN_FRACTION of the pixels differ (by more than 2/255)
//   same A B                 the two images are identical
//   close A B MAX_FRACTION   at most MAX_FRACTION of the pixels differ (by more than 2/255)
//   within A B MAX_LEVELS    same size, and no channel of any pixel differs by more than MAX_LEVELS/255
//   narrower WIDE NARROW     NARROW's specular highlight covers fewer pixels than WIDE's (both > 0)
//   faceted IMG              the object is made of flat-coloured polygons
//   smooth IMG               the object's colours vary smoothly (no flat polygons)
//   less-highlight LESS MORE LESS's highlight area is under half of MORE's, which has one
//   colours IMG R,G,B ...    every listed colour appears (within 12 per channel) in at least 6 pixels
//   no-colour IMG R,G,B      the colour appears (within 12 per channel) in fewer than 6 pixels
//   heat-legend IMG          a colour bar: brightness rises left to right, from near black to near white
//   reddish IMG MIN_PIXELS   at least MIN_PIXELS pixels of error-message red (the explorer's error text)
//   lit IMG                  an object clearly brighter than the background covers part of the image
//   sum A B C SUM            A + B + C = SUM per pixel (within 3/255) on the object: the term views add up
//   greyish IMG MIN_PIXELS   at least MIN_PIXELS light, unsaturated pixels (a wireframe overlay's lines)
//   luminance IMG MIN MAX    the mean luminance (Rec. 709 weights of the 8-bit values, 0..1) lies in [MIN, MAX]
//
// Any IMG may name a rectangle of a file as FILE@X,Y,W,H (PNG pixels, top-left origin), so a check
// can look at one pane of a split viewport or at a legend.
//
// Exit status 0 when the check holds, 1 when it does not, 2 for bad arguments or unreadable files.
// Every check prints what it measured, so a failing CTest log says why.
//
// The highlight measure assumes the tests' scenes: a saturated red object (k_d and k_a have no green)
// under white lights with a grey k_s, so the green channel is the specular term alone.
#include "shadelab/image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Rgb {
    int r = 0, g = 0, b = 0;
    bool operator==(const Rgb&) const = default;
    auto operator<=>(const Rgb&) const = default;
};

struct Picture {
    int width = 0, height = 0;
    std::vector<Rgb> pixels;
    const Rgb& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// "FILE" or "FILE@X,Y,W,H": the whole picture or that rectangle of it.
Picture load(const std::string& spec) {
    std::string path = spec;
    int cx = 0, cy = 0, cw = -1, ch = -1;
    if (const auto at = spec.rfind('@'); at != std::string::npos) {
        path = spec.substr(0, at);
        if (std::sscanf(spec.c_str() + at + 1, "%d,%d,%d,%d", &cx, &cy, &cw, &ch) != 4 || cw <= 0 || ch <= 0)
            throw std::runtime_error("bad crop in \"" + spec + "\" (expected FILE@X,Y,W,H)");
    }
    const shadelab::Image image = shadelab::readPng(path);
    if (cw < 0) {
        cw = image.width;
        ch = image.height;
    }
    if (cx < 0 || cy < 0 || cx + cw > image.width || cy + ch > image.height)
        throw std::runtime_error("crop " + spec + " leaves the " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " picture");
    Picture p;
    p.width = cw;
    p.height = ch;
    p.pixels.reserve(static_cast<std::size_t>(cw) * ch);
    const auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (int y = cy; y < cy + ch; ++y) {
        for (int x = cx; x < cx + cw; ++x) {
            const auto& px = image.at(x, y);
            p.pixels.push_back({byte(px.r), byte(px.g), byte(px.b)});
        }
    }
    return p;
}

int maxChannelDifference(const Rgb& a, const Rgb& b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
// Brightness as the largest channel: a saturated red object is lit even though its luma is low.
double brightness(const Rgb& c) { return std::max({c.r, c.g, c.b}) / 255.0; }

struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
};

// The background is what the viewport's corners show (the object is centred and never fills them).
Rgb backgroundOf(const Picture& p, const Rect& r) {
    std::vector<Rgb> corners{p.at(r.x + 2, r.y + 2), p.at(r.x + r.w - 3, r.y + 2), p.at(r.x + 2, r.y + r.h - 3),
                             p.at(r.x + r.w - 3, r.y + r.h - 3)};
    std::sort(corners.begin(), corners.end());
    return corners[1];
}

// Pixels of the object: those that differ clearly from the background.
std::vector<std::pair<int, int>> objectPixels(const Picture& p, const Rect& r) {
    const Rgb background = backgroundOf(p, r);
    std::vector<std::pair<int, int>> out;
    for (int y = r.y; y < r.y + r.h; ++y) {
        for (int x = r.x; x < r.x + r.w; ++x) {
            if (maxChannelDifference(p.at(x, y), background) > 8) out.emplace_back(x, y);
        }
    }
    return out;
}

Rect whole(const Picture& p) { return {0, 0, p.width, p.height}; }

int checkWindow(const Picture& p, const Rect& viewport) {
    bool ok = true;
    if (viewport.w < 64 || viewport.h < 64 || viewport.x + viewport.w > p.width || viewport.y + viewport.h > p.height) {
        std::printf("viewport %d,%d %dx%d does not fit the %dx%d screenshot\n", viewport.x, viewport.y, viewport.w,
                    viewport.h, p.width, p.height);
        return 1;
    }
    // The panel: right of the viewport. Dear ImGui's dark style paints its windows (15,15,15) with
    // blue-tinted headers and frames and near-white text.
    const int panel_x0 = viewport.x + viewport.w + 4, panel_x1 = p.width - 4;
    const int panel_y0 = viewport.y + 4, panel_y1 = viewport.y + viewport.h - 4;
    long total = 0, window_bg = 0, bluish = 0, text = 0;
    for (int y = panel_y0; y < panel_y1; ++y) {
        for (int x = panel_x0; x < panel_x1; ++x) {
            const Rgb& c = p.at(x, y);
            ++total;
            if (maxChannelDifference(c, Rgb{15, 15, 15}) <= 3) ++window_bg;
            if (c.b > c.r + 30 && c.b > 60) ++bluish;
            if (c.r > 200 && c.g > 200 && c.b > 200) ++text;
        }
    }
    const double bg_fraction = total ? static_cast<double>(window_bg) / total : 0.0;
    const double blue_fraction = total ? static_cast<double>(bluish) / total : 0.0;
    const double text_fraction = total ? static_cast<double>(text) / total : 0.0;
    std::printf("panel %dx%d: window background %.1f%%, blue widgets %.1f%%, text %.2f%%\n", panel_x1 - panel_x0,
                panel_y1 - panel_y0, 100 * bg_fraction, 100 * blue_fraction, 100 * text_fraction);
    if (total == 0 || bg_fraction < 0.2 || blue_fraction < 0.05 || text_fraction < 0.002) {
        std::printf("FAIL: no Dear ImGui panel right of the viewport\n");
        ok = false;
    }

    // The object: the viewport's centre is lit, clearly brighter than the background.
    const Rgb background = backgroundOf(p, viewport);
    const int cx = viewport.x + viewport.w / 2, cy = viewport.y + viewport.h / 2;
    const int half = std::min(viewport.w, viewport.h) / 10;
    double centre_brightness = 0.0, brightest = 0.0;  // max(r, g, b) in [0, 1]
    int n = 0;
    for (int y = cy - half; y <= cy + half; ++y) {
        for (int x = cx - half; x <= cx + half; ++x) {
            const double l = brightness(p.at(x, y));
            centre_brightness += l;
            brightest = std::max(brightest, l);
            ++n;
        }
    }
    centre_brightness /= n;
    const std::size_t covered = objectPixels(p, viewport).size();
    const double coverage = static_cast<double>(covered) / (static_cast<double>(viewport.w) * viewport.h);
    std::printf("viewport: background %.3f, centre %.3f (brightest %.3f), object covers %.1f%%\n",
                brightness(background), centre_brightness, brightest, 100 * coverage);
    if (centre_brightness < brightness(background) + 0.15 || brightest < 0.4 || coverage < 0.05) {
        std::printf("FAIL: the object in the viewport is not lit\n");
        ok = false;
    }
    return ok ? 0 : 1;
}

// The share of pixels that differ by more than 2/255 in some channel; -1 for different sizes.
double differingFraction(const Picture& a, const Picture& b) {
    if (a.width != b.width || a.height != b.height) {
        std::printf("sizes differ (%dx%d vs %dx%d)\n", a.width, a.height, b.width, b.height);
        return -1.0;
    }
    long differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += maxChannelDifference(a.pixels[i], b.pixels[i]) > 2;
    return static_cast<double>(differing) / static_cast<double>(a.pixels.size());
}

int checkDiffer(const Picture& a, const Picture& b, double min_fraction) {
    const double fraction = differingFraction(a, b);
    if (fraction < 0.0) return 1;
    std::printf("%.2f%% of the pixels differ (need at least %.2f%%)\n", 100 * fraction, 100 * min_fraction);
    return fraction >= min_fraction ? 0 : 1;
}

int checkClose(const Picture& a, const Picture& b, double max_fraction) {
    const double fraction = differingFraction(a, b);
    if (fraction < 0.0) return 1;
    std::printf("%.2f%% of the pixels differ (allowed at most %.2f%%)\n", 100 * fraction, 100 * max_fraction);
    return fraction <= max_fraction ? 0 : 1;
}

int checkSame(const Picture& a, const Picture& b) {
    if (a.width != b.width || a.height != b.height) {
        std::printf("sizes differ (%dx%d vs %dx%d)\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    int worst = 0;
    long differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int d = maxChannelDifference(a.pixels[i], b.pixels[i]);
        worst = std::max(worst, d);
        differing += d > 0;
    }
    std::printf("%ld pixels differ, by at most %d/255\n", differing, worst);
    return differing == 0 ? 0 : 1;
}

int checkWithin(const Picture& a, const Picture& b, int max_levels) {
    if (a.width != b.width || a.height != b.height) {
        std::printf("sizes differ (%dx%d vs %dx%d)\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    int worst = 0;
    long over = 0;
    long differing = 0;
    std::size_t worst_at = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int d = maxChannelDifference(a.pixels[i], b.pixels[i]);
        if (d > worst) {
            worst = d;
            worst_at = i;
        }
        differing += d > 0;
        over += d > max_levels;
    }
    const Rgb& pa = a.pixels[worst_at];
    const Rgb& pb = b.pixels[worst_at];
    std::printf("%ld of %zu pixels differ, %ld by more than %d/255; the largest difference is %d/255 at (%zu, %zu): "
                "(%d,%d,%d) vs (%d,%d,%d)\n",
                differing, a.pixels.size(), over, max_levels, worst, worst_at % a.width, worst_at / a.width, pa.r, pa.g,
                pa.b, pb.r, pb.g, pb.b);
    return over == 0 ? 0 : 1;
}

long highlightArea(const Picture& p) {
    long area = 0;
    for (const auto& [x, y] : objectPixels(p, whole(p))) area += p.at(x, y).g >= 26;  // specular >= 0.1
    return area;
}

int checkNarrower(const Picture& wide, const Picture& narrow) {
    const long a = highlightArea(wide), b = highlightArea(narrow);
    std::printf("highlight area: %ld px, then %ld px\n", a, b);
    if (a == 0 || b == 0) {
        std::printf("FAIL: no highlight to compare\n");
        return 1;
    }
    // Clearly narrower, not one pixel's worth of noise.
    return b < 0.8 * static_cast<double>(a) ? 0 : 1;
}

// The share of the object's inner pixels whose four neighbours all have exactly its colour. Flat
// shading paints whole polygons in one colour (close to 1); interpolated colours change from pixel to
// pixel almost everywhere, even in 8 bits.
double uniformShare(const Picture& p) {
    const auto pixels = objectPixels(p, whole(p));
    const Rgb background = backgroundOf(p, whole(p));
    long inner = 0, uniform = 0;
    for (const auto& [x, y] : pixels) {
        if (x < 1 || y < 1 || x >= p.width - 1 || y >= p.height - 1) continue;
        const Rgb& c = p.at(x, y);
        const Rgb n[4] = {p.at(x - 1, y), p.at(x + 1, y), p.at(x, y - 1), p.at(x, y + 1)};
        bool at_silhouette = false;
        for (const Rgb& q : n) at_silhouette |= maxChannelDifference(q, background) <= 8;
        if (at_silhouette) continue;
        ++inner;
        uniform += n[0] == c && n[1] == c && n[2] == c && n[3] == c;
    }
    return inner ? static_cast<double>(uniform) / inner : 0.0;
}

int checkFaceted(const Picture& p, bool want_faceted) {
    std::set<Rgb> colours;
    for (const auto& [x, y] : objectPixels(p, whole(p))) colours.insert(p.at(x, y));
    const double share = uniformShare(p);
    std::printf("object: %zu distinct colours, %.1f%% of inner pixels inside a flat-coloured patch\n", colours.size(),
                100 * share);
    return (want_faceted ? share > 0.8 : share < 0.6) ? 0 : 1;
}

int checkLessHighlight(const Picture& less, const Picture& more) {
    const long a = highlightArea(less), b = highlightArea(more);
    std::printf("highlight area: %ld px, against %ld px\n", a, b);
    if (b == 0) {
        std::printf("FAIL: the second picture has no highlight\n");
        return 1;
    }
    return static_cast<double>(a) < 0.5 * static_cast<double>(b) ? 0 : 1;
}

int checkColours(const Picture& p, const std::vector<Rgb>& wanted) {
    bool ok = true;
    for (const Rgb& w : wanted) {
        long count = 0;
        for (const Rgb& c : p.pixels) count += maxChannelDifference(c, w) <= 12;
        std::printf("colour (%d, %d, %d): %ld pixel(s)\n", w.r, w.g, w.b, count);
        if (count < 6) ok = false;
    }
    if (!ok) std::printf("FAIL: a colour is missing\n");
    return ok ? 0 : 1;
}

int checkNoColour(const Picture& p, const Rgb& unwanted) {
    long count = 0;
    for (const Rgb& c : p.pixels) count += maxChannelDifference(c, unwanted) <= 12;
    std::printf("colour (%d, %d, %d): %ld pixel(s)\n", unwanted.r, unwanted.g, unwanted.b, count);
    if (count >= 6) std::printf("FAIL: the colour is there\n");
    return count < 6 ? 0 : 1;
}

int checkHeatLegend(const Picture& p) {
    // The bar's middle row, averaged over a few pixels per sample.
    const int y = p.height / 2;
    constexpr int kSamples = 8;
    std::vector<double> samples;
    for (int i = 0; i < kSamples; ++i) {
        const int x0 = i * p.width / kSamples, x1 = std::max(x0 + 1, (i + 1) * p.width / kSamples);
        double sum = 0.0;
        for (int x = x0; x < x1; ++x) {
            const Rgb& c = p.at(x, y);
            sum += (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
        }
        samples.push_back(sum / (x1 - x0));
    }
    bool rising = true;
    for (int i = 0; i + 1 < kSamples; ++i) rising &= samples[i + 1] > samples[i];
    std::printf("legend luminance:");
    for (double v : samples) std::printf(" %.3f", v);
    std::printf("\n");
    const bool ends = samples.front() < 0.1 && samples.back() > 0.85;
    if (!rising || !ends) std::printf("FAIL: not a dark-to-bright colour bar\n");
    return rising && ends ? 0 : 1;
}

int checkReddish(const Picture& p, long min_pixels) {
    long count = 0;
    for (const Rgb& c : p.pixels) count += c.r > 180 && c.g < 150 && c.b < 140 && c.r > c.g + 60;
    std::printf("%ld reddish pixel(s) (need %ld)\n", count, min_pixels);
    return count >= min_pixels ? 0 : 1;
}

int checkGreyish(const Picture& p, long min_pixels) {
    long count = 0;
    for (const Rgb& c : p.pixels) {
        const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
        count += hi > 150 && hi - lo < 40;
    }
    std::printf("%ld light grey pixel(s) (need %ld)\n", count, min_pixels);
    return count >= min_pixels ? 0 : 1;
}

int checkLit(const Picture& p) {
    const Rgb background = backgroundOf(p, whole(p));
    const auto object = objectPixels(p, whole(p));
    double brightest = 0.0;
    for (const auto& [x, y] : object) brightest = std::max(brightest, brightness(p.at(x, y)));
    const double coverage = static_cast<double>(object.size()) / (static_cast<double>(p.width) * p.height);
    std::printf("background %.3f, object covers %.1f%%, brightest %.3f\n", brightness(background), 100 * coverage, brightest);
    return coverage > 0.05 && brightest > brightness(background) + 0.3 ? 0 : 1;
}

int checkLuminance(const Picture& p, double min, double max) {
    double sum = 0.0;
    for (const Rgb& c : p.pixels) sum += (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
    const double mean = p.pixels.empty() ? 0.0 : sum / static_cast<double>(p.pixels.size());
    std::printf("mean luminance %.3f (expected %.3f to %.3f) over %dx%d pixels\n", mean, min, max, p.width, p.height);
    return mean >= min && mean <= max ? 0 : 1;
}

int checkSum(const Picture& a, const Picture& b, const Picture& c, const Picture& sum) {
    for (const Picture* p : {&b, &c, &sum}) {
        if (p->width != a.width || p->height != a.height) {
            std::printf("FAIL: the pictures differ in size\n");
            return 1;
        }
    }
    const Rgb background = backgroundOf(sum, whole(sum));
    long compared = 0, off = 0;
    int worst = 0;
    for (std::size_t i = 0; i < sum.pixels.size(); ++i) {
        const Rgb& s = sum.pixels[i];
        if (maxChannelDifference(s, background) <= 8) continue;          // not the object
        if (std::max({s.r, s.g, s.b}) >= 250) continue;                 // clamped in 8 bits
        const Rgb parts{a.pixels[i].r + b.pixels[i].r + c.pixels[i].r, a.pixels[i].g + b.pixels[i].g + c.pixels[i].g,
                        a.pixels[i].b + b.pixels[i].b + c.pixels[i].b};
        const int d = maxChannelDifference(parts, s);
        worst = std::max(worst, d);
        ++compared;
        off += d > 3;
    }
    std::printf("%ld object pixels compared, %ld off by more than 3/255 (worst %d/255)\n", compared, off, worst);
    return compared > 100 && off == 0 ? 0 : 1;
}

std::vector<Rgb> parseColours(int count, char** args) {
    std::vector<Rgb> colours;
    for (int i = 0; i < count; ++i) {
        Rgb c;
        if (std::sscanf(args[i], "%d,%d,%d", &c.r, &c.g, &c.b) != 3) throw std::runtime_error(std::string("bad colour ") + args[i]);
        colours.push_back(c);
    }
    return colours;
}

int usage() {
    std::fprintf(stderr,
                 "usage: shadelab_screenshot_check window IMG VX VY VW VH | differ A B MIN_FRACTION |\n"
                 "                                 close A B MAX_FRACTION | same A B | within A B MAX_LEVELS |\n"
                 "                                 narrower WIDE NARROW | faceted IMG | smooth IMG |\n"
                 "                                 less-highlight LESS MORE | colours IMG R,G,B... | heat-legend IMG |\n"
                 "                                 reddish IMG N | greyish IMG N | lit IMG | sum A B C SUM\n"
                 "  (IMG may be FILE@X,Y,W,H: a rectangle of FILE)\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) return usage();
    const std::string command = argv[1];
    try {
        if (command == "window" && argc == 7) {
            return checkWindow(load(argv[2]), Rect{std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6])});
        }
        if (command == "differ" && argc == 5) return checkDiffer(load(argv[2]), load(argv[3]), std::atof(argv[4]));
        if (command == "close" && argc == 5) return checkClose(load(argv[2]), load(argv[3]), std::atof(argv[4]));
        if (command == "same" && argc == 4) return checkSame(load(argv[2]), load(argv[3]));
        if (command == "within" && argc == 5) return checkWithin(load(argv[2]), load(argv[3]), std::atoi(argv[4]));
        if (command == "narrower" && argc == 4) return checkNarrower(load(argv[2]), load(argv[3]));
        if (command == "faceted" && argc == 3) return checkFaceted(load(argv[2]), true);
        if (command == "smooth" && argc == 3) return checkFaceted(load(argv[2]), false);
        if (command == "less-highlight" && argc == 4) return checkLessHighlight(load(argv[2]), load(argv[3]));
        if (command == "colours" && argc >= 4) return checkColours(load(argv[2]), parseColours(argc - 3, argv + 3));
        if (command == "no-colour" && argc == 4) return checkNoColour(load(argv[2]), parseColours(1, argv + 3).at(0));
        if (command == "heat-legend" && argc == 3) return checkHeatLegend(load(argv[2]));
        if (command == "reddish" && argc == 4) return checkReddish(load(argv[2]), std::atol(argv[3]));
        if (command == "greyish" && argc == 4) return checkGreyish(load(argv[2]), std::atol(argv[3]));
        if (command == "lit" && argc == 3) return checkLit(load(argv[2]));
        if (command == "luminance" && argc == 5) return checkLuminance(load(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
        if (command == "sum" && argc == 6) return checkSum(load(argv[2]), load(argv[3]), load(argv[4]), load(argv[5]));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab_screenshot_check: %s\n", e.what());
        return 2;
    }
    return usage();
}
