#include "image/png.hpp"

#include <gtest/gtest.h>

#include <random>

#include "io/io_test_helpers.hpp"

namespace hrt::image {
namespace {

using hrt::testing::buildZip;
using hrt::testing::encodeTestPng;
using hrt::testing::solidPng;

uint32_t crc32(std::string_view bytes) {
  uint32_t crc = 0xffffffffu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A hand-made RGBA8 PNG whose IDAT is `zlib` (no check that it matches the size).
std::string handMadePng(uint32_t width, uint32_t height, const std::string& zlib) {
  const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

// zlib-wrapped deflate of `data`, using libzip's deflate (the raw stream of a ZIP entry).
std::string zlibCompress(const std::string& data) {
  const std::string zip = buildZip({{"z", data, true}});
  auto le = [&](size_t at, int n) {
    uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(zip[at + i]);
    return v;
  };
  const uint32_t compressed = le(18, 4);
  const size_t start = 30 + le(26, 2) + le(28, 2);
  uint32_t a = 1, b = 0;  // adler32
  for (unsigned char c : data) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  return std::string("\x78\x01", 2) + zip.substr(start, compressed) + be32(b << 16 | a);
}

TEST(IoPng, ReadsSizeFromTheHeader) {
  auto size = readPngSize(solidPng(7, 3, 1, 2, 3, 255), "a.png");
  ASSERT_TRUE(size) << size.error().toString();
  EXPECT_EQ(size->width, 7);
  EXPECT_EQ(size->height, 3);
}

TEST(IoPng, SizeOfNonPngAndTruncatedHeaders) {
  auto text = readPngSize("<?xml?>", "a.png");
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().where.file, "a.png");
  EXPECT_EQ(text.error().message, "not a PNG file (no PNG signature)");
  const std::string png = solidPng(2, 2, 0, 0, 0, 0);
  for (size_t n = 0; n < 29; ++n) {
    auto r = readPngSize(png.substr(0, n), "cut.png");
    ASSERT_FALSE(r) << n;
    EXPECT_EQ(r.error().where.file, "cut.png");
  }
  EXPECT_TRUE(readPngSize(png.substr(0, 29), "cut.png"));  // the IHDR data is all it needs
  std::string zeroWidth = png;
  zeroWidth.replace(16, 4, be32(0));
  EXPECT_FALSE(readPngSize(zeroWidth, "z.png"));
  std::string notIhdr = png;
  notIhdr.replace(12, 4, "IDAT");
  EXPECT_FALSE(readPngSize(notIhdr, "i.png"));
}

TEST(IoPng, DecodesToPremultipliedRgba) {
  const std::vector<uint8_t> straight = {
      200, 100, 50,  128,  // half transparent
      10,  20,  30,  255,  // opaque: unchanged
      255, 255, 255, 0,    // transparent: all zero
      255, 0,   255, 1,
  };
  auto image = decodePng(encodeTestPng(2, 2, straight), "p.png", {});
  ASSERT_TRUE(image) << image.error().toString();
  EXPECT_EQ(image->width, 2);
  EXPECT_EQ(image->height, 2);
  EXPECT_EQ(image->rgba,
            (std::vector<uint8_t>{100, 50, 25, 128, 10, 20, 30, 255, 0, 0, 0, 0, 1, 0, 1, 1}));
}

TEST(IoPng, DecodesGreyAndGreyAlpha) {
  std::string grey;
  const std::vector<uint8_t> g = {0, 128, 255};
  stbi_write_png_to_func(
      [](void* c, void* d, int n) {
        static_cast<std::string*>(c)->append(static_cast<char*>(d), static_cast<size_t>(n));
      },
      &grey, 3, 1, 1, g.data(), 3);
  auto image = decodePng(grey, "g.png", {});
  ASSERT_TRUE(image) << image.error().toString();
  EXPECT_EQ(image->rgba,
            (std::vector<uint8_t>{0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255}));
}

TEST(IoPng, EncodeDecodeRoundTripsEveryPremultipliedValue) {
  // Every (colour ≤ alpha) pair: un-premultiplying on encode and premultiplying on decode is exact.
  Image image;
  image.width = 256;
  image.height = 256;
  for (int a = 0; a < 256; ++a) {
    for (int c = 0; c < 256; ++c) {
      const auto v = static_cast<uint8_t>(std::min(c, a));
      image.rgba.insert(image.rgba.end(), {v, v, static_cast<uint8_t>(a / 2 < v ? a / 2 : v),
                                           static_cast<uint8_t>(a)});
    }
  }
  auto png = encodePng(image);
  ASSERT_TRUE(png) << png.error().toString();
  auto back = decodePng(*png, "r.png", {});
  ASSERT_TRUE(back) << back.error().toString();
  EXPECT_EQ(back->rgba, image.rgba);
}

TEST(IoPng, EncodeRefusesInconsistentImages) {
  Image bad;
  bad.width = 2;
  bad.height = 2;
  bad.rgba.resize(15);
  EXPECT_FALSE(encodePng(bad));
  EXPECT_FALSE(encodePng(Image{}));
}

TEST(IoPng, CorruptPngsAreErrors) {
  const std::string png = solidPng(16, 16, 9, 8, 7, 200);
  for (size_t n = 0; n < png.size() - 12; ++n) {  // every cut before IEND
    auto r = decodePng(png.substr(0, n), "cut.png", {});
    EXPECT_FALSE(r) << n;
    if (!r) {
      EXPECT_EQ(r.error().where.file, "cut.png");
    }
  }
  std::mt19937 rng(99);
  for (int i = 0; i < 2000; ++i) {  // must not crash; most are errors
    std::string damaged = png;
    damaged[8 + rng() % (damaged.size() - 8)] ^= static_cast<char>(1 + rng() % 255);
    auto r = decodePng(damaged, "flip.png", {});
    if (r) {
      EXPECT_EQ(r->rgba.size(), static_cast<size_t>(r->width) * r->height * 4);
    }
  }
}

TEST(IoPng, HugeDeclaredSizeIsRefusedBeforeDecoding) {
  // A 100000 x 100000 header over a few bytes of data: refused from the header alone.
  const std::string png = handMadePng(100000, 100000, zlibCompress(std::string(10, '\0')));
  auto size = readPngSize(png, "huge.png");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 100000);
  auto r = decodePng(png, "huge.png", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "huge.png");
  EXPECT_NE(r.error().message.find("more than the limit of 16384 per side"), std::string::npos)
      << r.error().message;
  LoadLimits small;
  small.maxImageSide = 8;
  EXPECT_FALSE(decodePng(solidPng(9, 1, 0, 0, 0, 255), "nine.png", small));
  EXPECT_TRUE(decodePng(solidPng(8, 8, 0, 0, 0, 255), "eight.png", small));
}

TEST(IoPng, DeflateBombIsRefused) {
  // 16 x 16 RGBA needs 16 * 65 = 1040 inflated bytes; this IDAT inflates to 24 MiB.
  const std::string png = handMadePng(16, 16, zlibCompress(std::string(24u << 20, '\0')));
  ASSERT_LT(png.size(), 100000u);
  auto r = decodePng(png, "bomb.png", {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where.file, "bomb.png");
  // The same stream sized right decodes: the cap only stops excess.
  auto fine = decodePng(handMadePng(16, 16, zlibCompress(std::string(1040, '\0'))), "ok.png", {});
  ASSERT_TRUE(fine) << fine.error().toString();
  EXPECT_EQ(fine->rgba, std::vector<uint8_t>(16 * 16 * 4, 0));
}

}  // namespace
}  // namespace hrt::image
