// render/image: the one image reader and writer, against values fixed here (exact bytes, half
// floats chosen to be exact) and inputs made with OpenImageIO directly (grey files, which the
// writer never makes), plus the messages it gives for bad input.

#include "render/image/ImageIo.h"
#include "render/image/Image.h"

#include <OpenImageIO/imageio.h>

#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

using namespace penumbra;

namespace {

const std::filesystem::path kOut = PENUMBRA_TEST_OUTPUT_DIR;

RgbaImage8 gradient(int width, int height) {
    RgbaImage8 image{width, height, {}};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.pixels.insert(image.pixels.end(), {uint8_t(10 * x + 1), uint8_t(40 * y + 2),
                                                     uint8_t(x + y), uint8_t(255 - 30 * x)});
    return image;
}

// A PNG of `channels` 8-bit channels (1: grey, 2: grey + alpha), written without render/image.
void writeGreyPng(const std::filesystem::path& file, int channels,
                  const std::vector<uint8_t>& values, int width) {
    std::filesystem::create_directories(file.parent_path());
    auto out = OIIO::ImageOutput::create(file.string());
    REQUIRE(out);
    OIIO::ImageSpec spec(width, int(values.size()) / (width * channels), channels,
                         OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1); // the values go into the file as given
    REQUIRE(out->open(file.string(), spec));
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, values.data()));
    REQUIRE(out->close());
}

} // namespace

TEST_CASE("an 8-bit PNG written and read back keeps every byte, alpha included") {
    const RgbaImage8 image = gradient(5, 3); // not square: catches row/column mix-ups
    // The folder does not exist yet: the writer makes it (scene-test output folders rely on it).
    const std::filesystem::path folder = kOut / "new-folder";
    std::filesystem::remove_all(folder);
    const std::filesystem::path file = folder / "gradient.png";
    REQUIRE(writeImage8(file, image) == "");
    std::string error;
    const std::optional<RgbaImage8> back = readImage8(file, error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->width == 5);
    CHECK(back->height == 3);
    CHECK(back->pixels == image.pixels);
    // writeImage picks the 8-bit image for .png whatever the float image holds.
    REQUIRE(writeImage(folder / "picked.png", image, RgbaImageF{}) == "");
    const std::optional<RgbaImage8> picked = readImage8(folder / "picked.png", error);
    REQUIRE_MESSAGE(picked, error);
    CHECK(picked->pixels == image.pixels);
}

TEST_CASE("grey files read with the value in R, G and B and their alpha in A") {
    std::string error;
    writeGreyPng(kOut / "grey.png", 1, {0, 100, 255, 7}, 2);
    const std::optional<RgbaImage8> grey = readImage8(kOut / "grey.png", error);
    REQUIRE_MESSAGE(grey, error);
    CHECK(grey->width == 2);
    CHECK(grey->height == 2);
    CHECK(grey->pixels ==
          std::vector<uint8_t>{0, 0, 0, 255, 100, 100, 100, 255, 255, 255, 255, 255, 7, 7, 7, 255});

    writeGreyPng(kOut / "grey-alpha.png", 2, {50, 200, 90, 0}, 2);
    const std::optional<RgbaImage8> greyAlpha = readImage8(kOut / "grey-alpha.png", error);
    REQUIRE_MESSAGE(greyAlpha, error);
    CHECK(greyAlpha->pixels == std::vector<uint8_t>{50, 50, 50, 200, 90, 90, 90, 0});

    // The float reader spreads grey the same way, with 8-bit values scaled to 0..1.
    const std::optional<RgbaImageF> greyF = readImageF(kOut / "grey.png", error);
    REQUIRE_MESSAGE(greyF, error);
    CHECK(greyF->at(1, 0)[0] == doctest::Approx(100.0 / 255.0));
    CHECK(greyF->at(1, 0)[2] == doctest::Approx(100.0 / 255.0));
    CHECK(greyF->at(1, 0)[3] == 1.0f);
}

TEST_CASE("an EXR keeps linear values beyond 1 as half floats") {
    // Each value is exact in a half float (11 significant bits), so the round trip is exact.
    RgbaImageF image{2, 1, {0.5f, 2.75f, 1024.0f, 1.0f, -3.5f, 0.125f, 0.0f, 0.25f}};
    const std::filesystem::path file = kOut / "linear.exr";
    REQUIRE(writeImage(file, RgbaImage8{}, image) == "");
    std::string error;
    const std::optional<RgbaImageF> back = readImageF(file, error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->width == 2);
    CHECK(back->height == 1);
    CHECK(back->pixels == image.pixels);
}

TEST_CASE("a JPEG drops alpha and reads back opaque at the same size") {
    RgbaImage8 image{8, 8, std::vector<uint8_t>(8 * 8 * 4, 0)};
    for (size_t i = 0; i < image.pixels.size(); i += 4)
        image.pixels[i] = 128, image.pixels[i + 1] = 64, image.pixels[i + 2] = 32,
        image.pixels[i + 3] = 10;
    const std::filesystem::path file = kOut / "flat.jpg";
    REQUIRE(writeImage8(file, image) == "");
    std::string error;
    const std::optional<RgbaImage8> back = readImage8(file, error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->width == 8);
    CHECK(back->height == 8);
    // A flat colour survives JPEG's quantisation to within a few levels.
    CHECK(std::abs(int(back->at(3, 4)[0]) - 128) <= 3);
    CHECK(std::abs(int(back->at(3, 4)[1]) - 64) <= 3);
    CHECK(std::abs(int(back->at(3, 4)[2]) - 32) <= 3);
    for (size_t i = 3; i < back->pixels.size(); i += 4)
        REQUIRE(back->pixels[i] == 255);
}

TEST_CASE("unreadable files give an error that names the file and its role") {
    std::string error;
    const std::filesystem::path missing = kOut / "missing.png";
    CHECK_FALSE(readImage8(missing, error));
    CHECK(error.starts_with(missing.string() + ": cannot read the image: "));
    CHECK_FALSE(readImageF(missing, error));
    CHECK(error.starts_with(missing.string() + ": cannot read the image: "));

    CHECK_FALSE(readImage8(PENUMBRA_CORRUPT_PNG, error, "the reference image"));
    CHECK(error.starts_with(std::string(PENUMBRA_CORRUPT_PNG) +
                            ": cannot read the reference image: "));

    // A PNG cut in half: an error, not a crash or a read past the data.
    const std::filesystem::path whole = kOut / "whole.png", cut = kOut / "cut.png";
    REQUIRE(writeImage8(whole, gradient(64, 64)) == "");
    std::ifstream in(whole, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    REQUIRE(bytes.size() > 100);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    CHECK_FALSE(readImage8(cut, error));
    CHECK(error.starts_with(cut.string() + ": cannot read the image: "));
}

TEST_CASE("writing refuses an unknown extension and an image whose size does not match") {
    const std::filesystem::path odd = kOut / "frame.xyz";
    CHECK(writeImage(odd, gradient(2, 2), RgbaImageF{}) ==
          odd.string() + ": cannot write the image: unknown extension '.xyz' (use .png, .jpg or "
                         ".exr)");
    CHECK_FALSE(std::filesystem::exists(odd));

    const std::filesystem::path short8 = kOut / "short.png";
    std::filesystem::remove(short8);
    RgbaImage8 image = gradient(2, 2);
    image.pixels.resize(12);
    CHECK(writeImage8(short8, image) ==
          short8.string() + ": cannot write the image: a 2x2 image needs 16 values, it holds 12");
    CHECK_FALSE(std::filesystem::exists(short8));

    const std::filesystem::path emptyF = kOut / "empty.exr";
    CHECK(writeImageF(emptyF, RgbaImageF{}) ==
          emptyF.string() + ": cannot write the image: the image is 0x0");
}

// Every file in `folder`, names only.
static std::vector<std::string> filesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST_CASE("writes go through a hidden temporary file that is renamed over the image") {
    const std::filesystem::path folder = kOut / "atomic";
    std::filesystem::remove_all(folder);
    const std::filesystem::path file = folder / "frame_00007.png";
    const std::filesystem::path temporary = temporaryImageName(file);
    CHECK(temporary.parent_path() == folder);
    CHECK(temporary.filename().string() ==
          ".frame_00007.partial-" + std::to_string(getpid()) + ".png");
    CHECK(isTemporaryImageOf(folder / ".frame_00007.partial-99.png", file));
    CHECK_FALSE(isTemporaryImageOf(folder / ".frame_00007.partial-99.exr", file));
    CHECK_FALSE(isTemporaryImageOf(folder / ".frame_00017.partial-99.png", file));
    CHECK_FALSE(isTemporaryImageOf(folder / "frame_00007.png", file));

    // A second write replaces the first whole; neither leaves its temporary file behind.
    REQUIRE(writeImage8(file, gradient(4, 2)) == "");
    const RgbaImage8 second = gradient(3, 5);
    REQUIRE(writeImage8(file, second) == "");
    CHECK(filesIn(folder) == std::vector<std::string>{"frame_00007.png"});
    std::string error;
    const std::optional<RgbaImage8> back = readImage8(file, error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->width == 3);
    CHECK(back->pixels == second.pixels);
}

TEST_CASE("a write that cannot be renamed into place says so and leaves no temporary file") {
    // The name is taken by a folder that is not empty: rename(2) refuses to replace it.
    const std::filesystem::path folder = kOut / "atomic-blocked";
    std::filesystem::remove_all(folder);
    const std::filesystem::path file = folder / "taken.png";
    std::filesystem::create_directories(file / "inside");
    const std::string error = writeImage8(file, gradient(2, 2));
    CHECK(error.starts_with(file.string() + ": cannot write the image: cannot rename " +
                            temporaryImageName(file).string() + " to it: "));
    CHECK(filesIn(folder) == std::vector<std::string>{"taken.png"});
    CHECK(std::filesystem::is_directory(file / "inside"));
}

TEST_CASE("flipRows reverses the rows and keeps each row's pixels in order") {
    RgbaImage8 image = gradient(2, 3);
    const RgbaImage8 original = image;
    flipRows(image);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < 4; ++c)
                CHECK(image.at(x, y)[c] == original.at(x, 2 - y)[c]);
    flipRows(image);
    CHECK(image.pixels == original.pixels);

    RgbaImageF floats{1, 2, {1, 2, 3, 4, 5, 6, 7, 8}};
    flipRows(floats);
    CHECK(floats.pixels == std::vector<float>{5, 6, 7, 8, 1, 2, 3, 4});

    RgbaImage8 wrong{2, 2, std::vector<uint8_t>(12)};
    CHECK_THROWS_WITH_AS(flipRows(wrong),
                         "flipRows: a 2x2 image holds 12 values, not width * height * 4",
                         std::invalid_argument);
}
