// test_image.cpp — PNG and PFM writers/readers: round trips, row order, sRGB, atomic writes, errors.
#include "shadelab/image.h"

#include "shadelab/file_writer.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("shadelab_image_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    static std::vector<unsigned char> bytesOf(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    static void writeBytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                    static_cast<std::streamsize>(bytes.size()));
    }
    fs::path dir_;
};

Image makeImage(int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<std::size_t>(width) * height);
    return image;
}

// Independent of image.cpp: the IEC 61966-2-1 encoding, then the nearest of 256 levels.
int srgbByte(double linear) {
    const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(encoded * 255.0));
}

// The message of the `Error` that `action` throws (a failure when it throws none).
template <typename Error>
std::string errorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no exception of the expected type was thrown";
    return {};
}
std::string imageErrorOf(const std::function<void()>& action) { return errorOf<ImageError>(action); }
std::string writeErrorOf(const std::function<void()>& action) { return errorOf<WriteError>(action); }

TEST_F(ImageFiles, PngRoundTripsEightBitLevelsExactly) {
    Image image = makeImage(5, 3);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float level = static_cast<float>((x * 37 + y * 91) % 256);
            image.at(x, y) = glm::vec4(level, 255.0f - level, static_cast<float>(x * 50), 255.0f - y * 60) / 255.0f;
        }
    }
    const fs::path path = dir_ / "round.png";
    writePng(image, path, false, PngAlpha::Keep);
    const Image back = readPng(path);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 4; ++c) {
                EXPECT_NEAR(back.at(x, y)[c], image.at(x, y)[c], 1e-6f) << x << "," << y << " channel " << c;
            }
        }
    }
}

TEST_F(ImageFiles, PngClampsAndRoundsToNearestLevel) {
    Image image = makeImage(4, 1);
    image.at(0, 0) = {-0.5f, 2.0f, 0.5f, 1.0f};             // below, above, exactly between 127 and 128
    image.at(1, 0) = {100.5f / 255.0f, 100.49f / 255.0f, 0.0f, 0.25f};
    image.at(2, 0) = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                      -std::numeric_limits<float>::infinity(), 1.0f};
    image.at(3, 0) = {1.0f, 0.0f, 1.0f / 255.0f, 0.0f};
    const fs::path path = dir_ / "clamp.png";
    writePng(image, path, false, PngAlpha::Keep);
    const Image back = readPng(path);
    const auto byte = [&](int x, int c) { return static_cast<int>(std::lround(back.at(x, 0)[c] * 255.0f)); };
    EXPECT_EQ(byte(0, 0), 0);
    EXPECT_EQ(byte(0, 1), 255);
    EXPECT_EQ(byte(0, 2), 128);  // 127.5 rounds up
    EXPECT_EQ(byte(1, 0), 101);
    EXPECT_EQ(byte(1, 1), 100);
    EXPECT_EQ(byte(1, 3), 64);   // 63.75
    EXPECT_EQ(byte(2, 0), 0);    // NaN written as 0
    EXPECT_EQ(byte(2, 1), 255);
    EXPECT_EQ(byte(2, 2), 0);
    EXPECT_EQ(byte(3, 2), 1);
    EXPECT_EQ(byte(3, 3), 0);
}

TEST_F(ImageFiles, SrgbUsesTheExactPiecewiseCurve) {
    const std::vector<float> linear = {0.0f, 0.002f, 0.0031308f, 0.01f, 0.18f, 0.5f, 0.9f, 1.0f};
    Image image = makeImage(static_cast<int>(linear.size()), 1);
    for (std::size_t i = 0; i < linear.size(); ++i) image.pixels[i] = {linear[i], linear[i], linear[i], 0.5f};
    const fs::path path = dir_ / "srgb.png";
    writePng(image, path, true, PngAlpha::Keep);
    const Image back = readPng(path);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        const int written = static_cast<int>(std::lround(back.pixels[i].r * 255.0f));
        EXPECT_EQ(written, srgbByte(linear[i])) << "linear " << linear[i];
        EXPECT_EQ(static_cast<int>(std::lround(back.pixels[i].a * 255.0f)), 128) << "alpha stays linear";
    }
    // The lecture-note value: linear 0.5 is sRGB 0.7354, 187.5 levels, written as 188 (a 2.2 power
    // law would give 186).
    EXPECT_EQ(static_cast<int>(std::lround(back.pixels[5].g * 255.0f)), 188);
    // Without the flag the same value is written linearly.
    writePng(image, path, false);
    EXPECT_EQ(static_cast<int>(std::lround(readPng(path).pixels[5].g * 255.0f)), 128);
}

TEST_F(ImageFiles, PngRowZeroIsTheTop) {
    Image image = makeImage(1, 2);
    image.at(0, 0) = {1, 0, 0, 1};  // top: red
    image.at(0, 1) = {0, 0, 1, 1};  // bottom: blue
    const fs::path path = dir_ / "rows.png";
    writePng(image, path);
    const Image back = readPng(path);
    EXPECT_EQ(back.at(0, 0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(back.at(0, 1), glm::vec4(0, 0, 1, 1));
}

TEST_F(ImageFiles, PfmRoundTripIsBitExact) {
    Image image = makeImage(3, 4);
    const float specials[] = {0.0f, -0.0f, 1.0f / 3.0f, -7.25f, 1e-40f, 3.4e38f, 1e-7f, 12345.678f};
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = {specials[i % 8], specials[(i + 3) % 8], specials[(i + 5) % 8], 1.0f};
    }
    const fs::path path = dir_ / "round.pfm";
    writePfm(image, path);
    const Image back = readPfm(path);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(std::bit_cast<std::uint32_t>(back.pixels[i][c]), std::bit_cast<std::uint32_t>(image.pixels[i][c]))
                << "pixel " << i << " channel " << c;
        }
        EXPECT_EQ(back.pixels[i].a, 1.0f);
    }
}

TEST_F(ImageFiles, PfmStoresTheBottomRowFirstLittleEndian) {
    Image image = makeImage(2, 2);
    image.at(0, 0) = {1, 2, 3, 1};  // top row
    image.at(1, 0) = {4, 5, 6, 1};
    image.at(0, 1) = {7, 8, 9, 1};  // bottom row
    image.at(1, 1) = {10, 11, 12, 1};
    const fs::path path = dir_ / "rows.pfm";
    writePfm(image, path);
    const std::vector<unsigned char> bytes = bytesOf(path);
    const std::string header = "PF\n2 2\n-1.0\n";
    ASSERT_EQ(bytes.size(), header.size() + 2 * 2 * 3 * 4);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(header.size())), header);
    const float expected[] = {7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6};
    for (std::size_t i = 0; i < 12; ++i) {
        const unsigned char* raw = bytes.data() + header.size() + 4 * i;
        // Assemble little-endian explicitly, so the check does not depend on the host's byte order.
        const std::uint32_t bits = raw[0] | (raw[1] << 8) | (raw[2] << 16) | (std::uint32_t{raw[3]} << 24);
        EXPECT_EQ(std::bit_cast<float>(bits), expected[i]) << "float " << i;
    }
}

TEST_F(ImageFiles, ReadPfmAcceptsBigEndianAndGreyscale) {
    // 1x2 grey, big-endian (positive scale): bottom value 0.25 first, then top 0.75.
    std::vector<unsigned char> bytes;
    const std::string header = "Pf\n1 2\n1.0\n";
    bytes.insert(bytes.end(), header.begin(), header.end());
    for (const float value : {0.25f, 0.75f}) {
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
        for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<unsigned char>(bits >> shift));
    }
    const fs::path path = dir_ / "grey.pfm";
    writeBytes(path, bytes);
    const Image image = readPfm(path);
    ASSERT_EQ(image.width, 1);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.75f, 0.75f, 0.75f, 1.0f));
    EXPECT_EQ(image.at(0, 1), glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
}

TEST_F(ImageFiles, ReadPfmRefusesMalformedFiles) {
    const fs::path path = dir_ / "bad.pfm";
    const auto refuse = [&](const std::string& content, const std::string& expected) {
        writeBytes(path, std::vector<unsigned char>(content.begin(), content.end()));
        const std::string message = imageErrorOf([&] { readPfm(path); });
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    };
    refuse("P6\n1 1\n255\nabc", "not a PFM file (magic 'P6'");
    refuse("PF\n0 1\n-1.0\n", "PFM width '0' must be an integer");
    refuse("PF\n1 x\n-1.0\n", "PFM height 'x' must be an integer");
    refuse("PF\n1 1\n0\n", "PFM scale '0' must be a non-zero number");
    refuse("PF\n1 1\n-1.0\n1234", "PFM raster has 4 bytes, but 1x1x3 floats need 12");
    refuse("PF\n1", "PFM header ends before the height");
    refuse("PF\n1 1\n-1.0", "PFM header must end with one whitespace byte after the scale");
    EXPECT_NE(imageErrorOf([&] { readPfm(dir_ / "missing.pfm"); }).find("missing.pfm: file not found"),
              std::string::npos);
}

TEST_F(ImageFiles, ReadPngRefusesFilesThatAreNotImages) {
    const fs::path path = dir_ / "text.png";
    const std::string text = "not a png";
    writeBytes(path, std::vector<unsigned char>(text.begin(), text.end()));
    const std::string message = imageErrorOf([&] { readPng(path); });
    EXPECT_NE(message.find("text.png: cannot decode the image"), std::string::npos) << message;
    EXPECT_NE(imageErrorOf([&] { readPng(dir_ / "none.png"); }).find("none.png: file not found"), std::string::npos);
}

TEST_F(ImageFiles, UnwritablePathsThrowWriteErrorNamingThePath) {
    const Image image = makeImage(2, 2);
    const fs::path missing_folder = dir_ / "no" / "such" / "folder" / "out.png";
    const std::string message = writeErrorOf([&] { writePng(image, missing_folder); });
    EXPECT_NE(message.find(missing_folder.string()), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
    // A "folder" that is really a file.
    const fs::path file = dir_ / "plain_file";
    std::ofstream(file) << "x";
    EXPECT_NE(writeErrorOf([&] { writePfm(image, file / "out.pfm"); }).find("is not a folder"), std::string::npos);
    // The target itself is a folder.
    EXPECT_NE(writeErrorOf([&] { writePng(image, dir_); }).find("Is a directory"), std::string::npos);
}

TEST_F(ImageFiles, RefusesInconsistentImages) {
    Image image = makeImage(2, 2);
    image.pixels.pop_back();
    EXPECT_NE(imageErrorOf([&] { writePng(image, dir_ / "a.png"); }).find("holds 3 pixels, but 2x2 needs 4"),
              std::string::npos);
    const Image empty;
    EXPECT_NE(imageErrorOf([&] { writePfm(empty, dir_ / "a.pfm"); }).find("0x0"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir_ / "a.png"));
}

TEST_F(ImageFiles, WritesAreAtomic) {
    const fs::path path = dir_ / "keep.png";
    Image first = makeImage(1, 1);
    first.at(0, 0) = {1, 0, 0, 1};
    writePng(first, path);
    const std::vector<unsigned char> before = bytesOf(path);
    // A failed write leaves the previous file as it was.
    Image broken = makeImage(3, 3);
    broken.pixels.resize(2);
    EXPECT_THROW(writePng(broken, path), ImageError);
    EXPECT_EQ(bytesOf(path), before);
    // A successful overwrite replaces it and leaves no temporary files behind.
    Image second = makeImage(2, 1);
    writePng(second, path);
    EXPECT_EQ(readPng(path).width, 2);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++entries;
    EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Renders carry coverage in alpha (0 on the background), so by default a PNG is written opaque: a
// saved picture must not turn its background transparent.
TEST(ImageFilesAlpha, PngIsOpaqueByDefaultAndKeepsAlphaOnRequest) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadelab-png-alpha-test";
    std::filesystem::create_directories(dir);
    Image image;
    image.width = 2;
    image.height = 1;
    image.pixels = {glm::vec4(0.2f, 0.4f, 0.6f, 0.0f), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)};
    writePng(image, dir / "opaque.png");
    const Image opaque = readPng(dir / "opaque.png");
    EXPECT_EQ(opaque.at(0, 0).a, 1.0f);
    EXPECT_NEAR(opaque.at(0, 0).g, 102.0f / 255.0f, 1e-6f);  // the background keeps its colour
    writePng(image, dir / "keep.png", false, PngAlpha::Keep);
    EXPECT_EQ(readPng(dir / "keep.png").at(0, 0).a, 0.0f);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// The extension picks the format; each one decodes back (stb_image reads PNG, JPEG, BMP, TGA and HDR).
TEST(ImageFormats, ExtensionPicksTheFormatCaseInsensitively) {
    EXPECT_EQ(imageFormatForPath("a.png"), ImageFormat::Png);
    EXPECT_EQ(imageFormatForPath("a.JPG"), ImageFormat::Jpeg);
    EXPECT_EQ(imageFormatForPath("dir.x/a.jpeg"), ImageFormat::Jpeg);
    EXPECT_EQ(imageFormatForPath("a.bmp"), ImageFormat::Bmp);
    EXPECT_EQ(imageFormatForPath("a.tga"), ImageFormat::Tga);
    EXPECT_EQ(imageFormatForPath("a.pfm"), ImageFormat::Pfm);
    EXPECT_EQ(imageFormatForPath("a.Hdr"), ImageFormat::Hdr);
    EXPECT_EQ(parseImageFormat("jpg"), ImageFormat::Jpeg);
    EXPECT_EQ(parseImageFormat("gif"), std::nullopt);
    EXPECT_TRUE(isFloatFormat(ImageFormat::Hdr));
    EXPECT_FALSE(isFloatFormat(ImageFormat::Tga));
}

TEST(ImageFormats, UnknownOrMissingExtensionIsRefusedListingTheSupportedOnes) {
    const std::string gif = imageErrorOf([] { imageFormatForPath("out.gif"); });
    EXPECT_NE(gif.find("unsupported extension \".gif\""), std::string::npos) << gif;
    EXPECT_NE(gif.find("png, jpg, jpeg, bmp, tga, pfm, hdr"), std::string::npos) << gif;
    const std::string none = imageErrorOf([] { imageFormatForPath("out"); });
    EXPECT_NE(none.find("no extension"), std::string::npos) << none;
    const std::string dash = imageErrorOf([] { writeImage(makeImage(1, 1), "-"); });
    EXPECT_NE(dash.find("standard output"), std::string::npos) << dash;
}

TEST(ImageFormats, EachFormatWritesWhatItsExtensionSays) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-image-formats-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    Image image = makeImage(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) image.at(x, y) = glm::vec4(x / 15.0f, y / 7.0f, 0.5f, 1.0f);
    struct Case {
        const char* name;
        std::string magic;
        float tolerance;  // of the red channel read back
    } cases[] = {{"a.png", "\x89PNG", 0.5f / 255.0f}, {"a.jpg", "\xff\xd8\xff", 12.0f / 255.0f},
                 {"a.bmp", "BM", 0.5f / 255.0f},       {"a.tga", "", 0.5f / 255.0f},
                 {"a.hdr", "#?RADIANCE", 0.02f}};
    for (const Case& c : cases) {
        const fs::path path = dir / c.name;
        writeImage(image, path, ImageWriteOptions{.jpeg_quality = 95});
        std::ifstream in(path, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        EXPECT_EQ(bytes.substr(0, c.magic.size()), c.magic) << c.name;
        const Image read = readPng(path);  // stb_image decodes every one of them
        ASSERT_EQ(read.width, 16) << c.name;
        EXPECT_NEAR(read.at(15, 3).r, 1.0f, c.tolerance) << c.name;
        EXPECT_NEAR(read.at(0, 3).r, 0.0f, c.tolerance) << c.name;
    }
    // A float image as the main output: PFM round-trips exactly, values over 1 included.
    image.at(3, 2) = glm::vec4(7.5f, 0.0f, 0.0f, 1.0f);
    writeImage(image, dir / "a.pfm");
    EXPECT_EQ(readPfm(dir / "a.pfm").at(3, 2).r, 7.5f);
    EXPECT_NE(imageErrorOf([&] { encodeImage(image, ImageFormat::Jpeg, ImageWriteOptions{.jpeg_quality = 0}); })
                  .find("1..100"),
              std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab
