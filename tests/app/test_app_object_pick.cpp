// Click to select and the selection's outline, from an object-id image (object_pick.h).
#include "object_pick.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace shadelab::app {
namespace {

// An id image as DebugImages::polygon holds it: y = object index + 1, 0 for the background.
Image idImage(int width, int height) {
    Image ids;
    ids.width = width;
    ids.height = height;
    ids.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::vec4(0.0f));
    return ids;
}

void fillRect(Image& ids, int x0, int y0, int x1, int y1, std::size_t object) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) ids.at(x, y) = glm::vec4(7.0f, static_cast<float>(object + 1), 0.0f, 0.0f);
}

std::set<std::pair<int, int>> pixelsOf(const std::vector<PixelRun>& runs) {
    std::set<std::pair<int, int>> pixels;
    for (const PixelRun& r : runs)
        for (int i = 0; i < r.length; ++i) EXPECT_TRUE(pixels.insert({r.x + i, r.y}).second) << "a pixel twice";
    return pixels;
}

TEST(ObjectPick, ReadsTheObjectIdUnderThePixel) {
    Image ids = idImage(20, 10);
    fillRect(ids, 2, 2, 8, 8, 0);    // object 0
    fillRect(ids, 10, 1, 18, 9, 5);  // object 5
    EXPECT_EQ(objectAtPixel(ids, 4, 4), std::optional<std::size_t>(0));
    EXPECT_EQ(objectAtPixel(ids, 12, 8), std::optional<std::size_t>(5));
    EXPECT_EQ(objectAtPixel(ids, 9, 4), std::nullopt) << "background between them";
    EXPECT_EQ(objectAtPixel(ids, 0, 0), std::nullopt);
    EXPECT_EQ(objectAtPixel(ids, -1, 4), std::nullopt) << "outside the image";
    EXPECT_EQ(objectAtPixel(ids, 20, 4), std::nullopt);
    EXPECT_EQ(objectAtPixel(ids, 4, 10), std::nullopt);
    Image broken = ids;
    broken.pixels.pop_back();
    EXPECT_EQ(objectAtPixel(broken, 4, 4), std::nullopt) << "pixels that do not match the size";
}

TEST(ObjectPick, IdsPastFloatsSmallIntegersStayExact) {
    Image ids = idImage(2, 1);
    ids.at(1, 0).y = 256.0f;  // object 255, the last of kMaxObjects
    EXPECT_EQ(objectAtPixel(ids, 1, 0), std::optional<std::size_t>(255));
}

TEST(ObjectPick, AClickIsAPressAndAReleaseWithinTheSlop) {
    EXPECT_TRUE(isClick(100.0, 50.0, 100.0, 50.0));
    EXPECT_TRUE(isClick(100.0, 50.0, 100.0 + kClickSlop, 50.0 - kClickSlop));
    EXPECT_FALSE(isClick(100.0, 50.0, 100.0 + kClickSlop + 0.5, 50.0));
    EXPECT_FALSE(isClick(100.0, 50.0, 100.0, 40.0));

    ClickTracker clicks;
    EXPECT_EQ(clicks.takeClick(), std::nullopt);
    clicks.released(3.0, 3.0);
    EXPECT_EQ(clicks.takeClick(), std::nullopt) << "a release without a press";
    clicks.pressed(10.0, 20.0);
    clicks.released(12.0, 21.0);
    EXPECT_EQ(clicks.takeClick(), (ClickTracker::Point{10.0, 20.0})) << "the press's point";
    EXPECT_EQ(clicks.takeClick(), std::nullopt) << "taken once";
    clicks.pressed(10.0, 20.0);
    clicks.released(60.0, 20.0);
    EXPECT_EQ(clicks.takeClick(), std::nullopt) << "an orbit drag";
    clicks.released(10.0, 20.0);
    EXPECT_EQ(clicks.takeClick(), std::nullopt) << "the press was used up by the drag's release";
}

TEST(ObjectPick, TheOutlineIsTheObjectsBorderBand) {
    Image ids = idImage(16, 12);
    fillRect(ids, 3, 2, 13, 10, 1);  // a 10 x 8 block of object 1
    const auto band1 = pixelsOf(outlineRuns(ids, 1, 1));
    // Width 1: the block's edge ring, 2 * 10 + 2 * 6 pixels.
    EXPECT_EQ(band1.size(), 32u);
    EXPECT_TRUE(band1.count({3, 2}) && band1.count({12, 9}) && band1.count({7, 2}) && band1.count({3, 6}));
    EXPECT_FALSE(band1.count({4, 3})) << "inside";
    EXPECT_FALSE(band1.count({2, 2})) << "outside the object";
    // Width 2: two rings, 32 + (2 * 8 + 2 * 4).
    const auto band2 = pixelsOf(outlineRuns(ids, 1, 2));
    EXPECT_EQ(band2.size(), 56u);
    for (const auto& p : band2) EXPECT_EQ(objectAtPixel(ids, p.first, p.second), std::optional<std::size_t>(1));
    EXPECT_TRUE(outlineRuns(ids, 0, 2).empty()) << "object 0 covers nothing";
    EXPECT_EQ(outlineRuns(ids, 1, 0), outlineRuns(ids, 1, 1)) << "a width below 1 is 1";
}

TEST(ObjectPick, TheOutlineFollowsWhatShowsAndTheImagesBorder) {
    Image ids = idImage(12, 6);
    fillRect(ids, 0, 0, 8, 6, 0);  // object 0 reaches the left, top and bottom borders
    fillRect(ids, 5, 0, 12, 6, 1); // object 1 in front hides its right part
    const auto outline = pixelsOf(outlineRuns(ids, 0, 1));
    EXPECT_TRUE(outline.count({0, 3})) << "the image's border counts as not covered";
    EXPECT_TRUE(outline.count({4, 3})) << "where object 1 hides it";
    EXPECT_FALSE(outline.count({5, 3})) << "a pixel of object 1";
    EXPECT_FALSE(outline.count({2, 3}));
    // Runs are whole rows: row 0 is one run from x = 0 to 4.
    const std::vector<PixelRun> runs = outlineRuns(ids, 0, 1);
    ASSERT_FALSE(runs.empty());
    EXPECT_EQ(runs.front(), (PixelRun{0, 0, 5}));
}

}  // namespace
}  // namespace shadelab::app
