// GIF encoder: round trips through stb_image's GIF decoder (compiled here, test-only, static).
#include "gif.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_GIF
#define STBI_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace hrt::tools {
using Image = RasterImage;

namespace {

using Rgba = std::array<uint8_t, 4>;

struct Decoded {
  int width = 0, height = 0, frames = 0;
  std::vector<int> delaysMs;
  std::vector<uint8_t> rgba;   // straight RGBA, frame after frame
  Rgba at(int frame, int x, int y) const {
    const size_t i = ((static_cast<size_t>(frame) * static_cast<size_t>(height) + static_cast<size_t>(y)) *
                          static_cast<size_t>(width) +
                      static_cast<size_t>(x)) *
                     4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

bool decode(const std::string& gif, Decoded& out) {
  int* delays = nullptr;
  int comp = 0;
  stbi_uc* pixels = stbi_load_gif_from_memory(reinterpret_cast<const stbi_uc*>(gif.data()), static_cast<int>(gif.size()),
                                              &delays, &out.width, &out.height, &out.frames, &comp, 4);
  if (pixels == nullptr) {
    ADD_FAILURE() << "stb_image: " << stbi_failure_reason();
    return false;
  }
  const size_t bytes = static_cast<size_t>(out.width) * static_cast<size_t>(out.height) * static_cast<size_t>(out.frames) * 4;
  out.rgba.assign(pixels, pixels + bytes);
  if (delays != nullptr) out.delaysMs.assign(delays, delays + out.frames);
  stbi_image_free(pixels);
  stbi_image_free(delays);
  return true;
}

Image makeImage(int32_t w, int32_t h) {
  return Image{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0)};
}

void setPixel(Image& img, int32_t x, int32_t y, Rgba c) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4;
  for (size_t k = 0; k < 4; ++k) img.rgba[i + k] = c[k];
}

Rgba getPixel(const Image& img, int32_t x, int32_t y) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}

// Premultiplies a straight colour (as the rasteriser's images are).
Rgba premultiply(Rgba c) {
  return {static_cast<uint8_t>((c[0] * c[3] + 127) / 255), static_cast<uint8_t>((c[1] * c[3] + 127) / 255),
          static_cast<uint8_t>((c[2] * c[3] + 127) / 255), c[3]};
}

TEST(IoGif, ThreeFramesRoundTripExactlyWithTransparency) {
  // Three 16×16 frames: a gradient of distinct colours per frame and a transparent area that moves
  // (coloured pixels at α < 128). 3 × 64 colours in all: one exact palette.
  std::vector<Image> frames;
  std::vector<std::vector<Rgba>> expected;   // straight colours; alpha 0 for transparent
  for (int f = 0; f < 3; ++f) {
    Image img = makeImage(16, 16);
    std::vector<Rgba> exp;
    for (int32_t y = 0; y < 16; ++y) {
      for (int32_t x = 0; x < 16; ++x) {
        const bool clear = (x < 5 && y < 5 && f == 0) || (x > 10 && y > 10 && f == 1) || (y == 8 && f == 2);
        const Rgba straight{static_cast<uint8_t>(16 * (x / 2) + f), static_cast<uint8_t>(16 * (y / 2)),
                            static_cast<uint8_t>(80 * f + 7), 255};
        if (clear) {
          setPixel(img, x, y, premultiply({straight[0], straight[1], straight[2], static_cast<uint8_t>(x * 8)}));
          exp.push_back({0, 0, 0, 0});
        } else {
          setPixel(img, x, y, straight);
          exp.push_back(straight);
        }
      }
    }
    frames.push_back(std::move(img));
    expected.push_back(std::move(exp));
  }
  const Result<std::string> gif = encodeGif(frames, 7, true);
  ASSERT_TRUE(gif.ok()) << gif.error().toString();
  EXPECT_EQ(gif->substr(0, 6), "GIF89a");
  EXPECT_NE(gif->find("NETSCAPE2.0"), std::string::npos);
  EXPECT_EQ(gif->back(), '\x3B');
  Decoded d;
  ASSERT_TRUE(decode(*gif, d));
  EXPECT_EQ(d.width, 16);
  EXPECT_EQ(d.height, 16);
  ASSERT_EQ(d.frames, 3);
  EXPECT_EQ(d.delaysMs, (std::vector<int>{70, 70, 70}));
  for (int f = 0; f < 3; ++f) {
    for (int32_t y = 0; y < 16; ++y) {
      for (int32_t x = 0; x < 16; ++x) {
        ASSERT_EQ(d.at(f, x, y), expected[f][static_cast<size_t>(y * 16 + x)]) << "frame " << f << " " << x << "," << y;
      }
    }
  }
}

TEST(IoGif, UnpremultipliesTranslucentPixels) {
  Image img = makeImage(4, 1);
  setPixel(img, 0, 0, premultiply({200, 100, 50, 128}));
  setPixel(img, 1, 0, premultiply({255, 0, 10, 200}));
  setPixel(img, 2, 0, premultiply({30, 60, 90, 127}));   // < 128: transparent
  setPixel(img, 3, 0, {0, 0, 0, 0});
  const Result<std::string> gif = encodeGif(std::span<const Image>(&img, 1), 10, false);
  ASSERT_TRUE(gif.ok());
  EXPECT_EQ(gif->find("NETSCAPE2.0"), std::string::npos);
  Decoded d;
  ASSERT_TRUE(decode(*gif, d));
  ASSERT_EQ(d.frames, 1);
  const Rgba c0 = d.at(0, 0, 0), c1 = d.at(0, 1, 0);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(c0[k], (Rgba{200, 100, 50, 0})[k], 1);
    EXPECT_NEAR(c1[k], (Rgba{255, 0, 10, 0})[k], 1);
  }
  EXPECT_EQ(c0[3], 255);
  EXPECT_EQ(c1[3], 255);
  EXPECT_EQ(d.at(0, 2, 0)[3], 0);
  EXPECT_EQ(d.at(0, 3, 0)[3], 0);
}

TEST(IoGif, ManyColoursAreQuantisedCloseToTheInput) {
  // 64×64 frames of 4096 distinct colours each: median cut to 256 per frame.
  std::vector<Image> frames;
  for (int f = 0; f < 2; ++f) {
    Image img = makeImage(64, 64);
    for (int32_t y = 0; y < 64; ++y) {
      for (int32_t x = 0; x < 64; ++x) {
        setPixel(img, x, y, {static_cast<uint8_t>(x * 4), static_cast<uint8_t>(y * 4), static_cast<uint8_t>((x + y + 40 * f) * 2 % 256), 255});
      }
    }
    frames.push_back(std::move(img));
  }
  const Result<std::string> gif = encodeGif(frames, 4, true);
  ASSERT_TRUE(gif.ok());
  Decoded d;
  ASSERT_TRUE(decode(*gif, d));
  ASSERT_EQ(d.frames, 2);
  for (int f = 0; f < 2; ++f) {
    std::set<uint32_t> colours;
    double totalError = 0;
    int maxError = 0;
    for (int32_t y = 0; y < 64; ++y) {
      for (int32_t x = 0; x < 64; ++x) {
        const Rgba got = d.at(f, x, y), want = getPixel(frames[static_cast<size_t>(f)], x, y);
        EXPECT_EQ(got[3], 255);
        for (size_t k = 0; k < 3; ++k) {
          const int e = std::abs(got[k] - want[k]);
          totalError += e;
          maxError = std::max(maxError, e);
        }
        colours.insert(uint32_t{got[0]} << 16 | uint32_t{got[1]} << 8 | got[2]);
      }
    }
    EXPECT_LE(colours.size(), 256u);
    EXPECT_GT(colours.size(), 200u);   // the palette is used
    EXPECT_LT(totalError / (64 * 64 * 3), 6.0) << "frame " << f;
    EXPECT_LE(maxError, 40) << "frame " << f;
  }
}

// Random indexed images of many sizes and palette sizes: exact round trips exercise the LZW code
// widths, the end-of-information width and the clear codes of a full table.
TEST(IoGif, LzwRoundTripsExactlyAtEverySizeAndPalette) {
  std::mt19937 rng(12345);
  struct Shape {
    int32_t w, h;
    int colours;
  };
  std::vector<Shape> shapes;
  for (int32_t n = 1; n <= 300; ++n) shapes.push_back({n, 1, 2});
  for (int32_t n = 1; n <= 120; ++n) shapes.push_back({n, 3, 5});
  for (int colours : {1, 2, 3, 4, 5, 8, 9, 16, 17, 100, 200, 255, 256}) {
    shapes.push_back({37, 29, colours});
    shapes.push_back({128, 128, colours});   // 16384 random pixels: table fills, clear codes
  }
  shapes.push_back({300, 200, 256});
  shapes.push_back({1000, 3, 3});
  for (const Shape& s : shapes) {
    std::vector<Rgba> palette;
    for (int i = 0; i < s.colours; ++i) {
      palette.push_back({static_cast<uint8_t>(i), static_cast<uint8_t>(255 - i), static_cast<uint8_t>(i * 7), 255});
    }
    Image img = makeImage(s.w, s.h);
    // Runs of repeated colours as well as noise, so that long strings get codes too.
    std::uniform_int_distribution<int> pick(0, s.colours - 1), run(1, 12);
    for (int32_t i = 0; i < s.w * s.h;) {
      const Rgba c = palette[static_cast<size_t>(pick(rng))];
      for (int r = (rng() % 3 == 0) ? run(rng) : 1; r > 0 && i < s.w * s.h; --r, ++i) setPixel(img, i % s.w, i / s.w, c);
    }
    const Result<std::string> gif = encodeGif(std::span<const Image>(&img, 1), 0, false);
    ASSERT_TRUE(gif.ok());
    Decoded d;
    ASSERT_TRUE(decode(*gif, d)) << s.w << "x" << s.h << " with " << s.colours;
    ASSERT_EQ(d.frames, 1);
    ASSERT_EQ(d.rgba, img.rgba) << s.w << "x" << s.h << " with " << s.colours;
  }
}

TEST(IoGif, AllTransparentAndSingleColourFrames) {
  Image clear = makeImage(5, 3);
  Image red = makeImage(5, 3);
  for (int32_t y = 0; y < 3; ++y) {
    for (int32_t x = 0; x < 5; ++x) setPixel(red, x, y, {255, 0, 0, 255});
  }
  const std::vector<Image> frames{clear, red, clear};
  const Result<std::string> gif = encodeGif(frames, 100, true);
  ASSERT_TRUE(gif.ok());
  Decoded d;
  ASSERT_TRUE(decode(*gif, d));
  ASSERT_EQ(d.frames, 3);
  for (int32_t x = 0; x < 5; ++x) {
    EXPECT_EQ(d.at(0, x, 1)[3], 0);
    EXPECT_EQ(d.at(1, x, 1), (Rgba{255, 0, 0, 255}));
    EXPECT_EQ(d.at(2, x, 1)[3], 0);   // the red frame is disposed of, not shown through
  }
  EXPECT_EQ(d.delaysMs, (std::vector<int>{1000, 1000, 1000}));
}

TEST(IoGif, PerFramePalettesWhenTheFramesTogetherHaveTooManyColours) {
  // Each frame has 200 colours, 600 in all: every frame still round-trips exactly.
  std::vector<Image> frames;
  for (int f = 0; f < 3; ++f) {
    Image img = makeImage(20, 10);
    for (int32_t i = 0; i < 200; ++i) {
      setPixel(img, i % 20, i / 20, {static_cast<uint8_t>(i), static_cast<uint8_t>(f * 50), static_cast<uint8_t>(f), 255});
    }
    setPixel(img, 0, 0, {0, 0, 0, 0});
    frames.push_back(std::move(img));
  }
  const Result<std::string> gif = encodeGif(frames, 3, true);
  ASSERT_TRUE(gif.ok());
  Decoded d;
  ASSERT_TRUE(decode(*gif, d));
  ASSERT_EQ(d.frames, 3);
  for (int f = 0; f < 3; ++f) {
    for (int32_t y = 0; y < 10; ++y) {
      for (int32_t x = 0; x < 20; ++x) {
        const Rgba want = (x == 0 && y == 0) ? Rgba{0, 0, 0, 0} : getPixel(frames[static_cast<size_t>(f)], x, y);
        ASSERT_EQ(d.at(f, x, y), want) << f << " " << x << "," << y;
      }
    }
  }
}

TEST(IoGif, IsDeterministic) {
  std::vector<Image> frames;
  std::mt19937 rng(99);
  for (int f = 0; f < 4; ++f) {
    Image img = makeImage(33, 17);
    for (auto& b : img.rgba) b = static_cast<uint8_t>(rng());
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
      for (size_t k = 0; k < 3; ++k) img.rgba[i + k] = static_cast<uint8_t>(img.rgba[i + k] * img.rgba[i + 3] / 255);
    }
    frames.push_back(std::move(img));
  }
  const Result<std::string> a = encodeGif(frames, 5, true), b = encodeGif(frames, 5, true);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  Decoded d;
  ASSERT_TRUE(decode(*a, d));
  EXPECT_EQ(d.frames, 4);
}

TEST(IoGif, RejectsBadInput) {
  EXPECT_FALSE(encodeGif({}, 5, true).ok());
  const std::vector<Image> mixed{makeImage(4, 4), makeImage(4, 5)};
  EXPECT_FALSE(encodeGif(mixed, 5, true).ok());
  Image bad = makeImage(4, 4);
  bad.rgba.pop_back();
  EXPECT_FALSE(encodeGif(std::span<const Image>(&bad, 1), 5, true).ok());
  const Image empty = makeImage(0, 4);
  EXPECT_FALSE(encodeGif(std::span<const Image>(&empty, 1), 5, true).ok());
  const Image wide{70000, 1, std::vector<uint8_t>(70000 * 4, 0)};
  EXPECT_FALSE(encodeGif(std::span<const Image>(&wide, 1), 5, true).ok());
}

}  // namespace
}  // namespace hrt::tools
