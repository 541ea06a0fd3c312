// encodePng(RasterImage) (hrt/render.hpp): rendered images as PNG bytes, straight alpha.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "hrt/render.hpp"
#include "image/png.hpp"

namespace hrt {
namespace {

TEST(RasterPng, RoundTripsPremultipliedPixels) {
  RasterImage img{2, 1, {255, 0, 0, 255, /* half-transparent green, premultiplied */ 0, 128, 0, 128}};
  const Result<std::string> png = encodePng(img);
  ASSERT_TRUE(png) << png.error().toString();
  const Result<image::Image> back = image::decodePng(*png, "x.png", LoadLimits{});
  ASSERT_TRUE(back) << back.error().toString();
  EXPECT_EQ(back->width, 2);
  EXPECT_EQ(back->height, 1);
  EXPECT_EQ(back->rgba, img.rgba);   // decodePng premultiplies again
}

TEST(RasterPng, ImpossibleImagesAreErrors) {
  const int32_t huge = std::numeric_limits<int32_t>::max();
  for (const RasterImage& img : {RasterImage{0, 0, {}}, RasterImage{-1, 1, {0, 0, 0, 0}}, RasterImage{1, 1, {}},
                                 RasterImage{2, 2, std::vector<uint8_t>(15)}, RasterImage{huge, huge, {}},
                                 RasterImage{1, huge, std::vector<uint8_t>(4)}}) {
    const Result<std::string> png = encodePng(img);
    ASSERT_FALSE(png) << img.width << "x" << img.height;
    EXPECT_EQ(png.error().code, ErrorCode::InvalidArgument);
    EXPECT_EQ(png.error().toString().rfind("cannot encode PNG: invalid image", 0), 0u) << png.error().toString();
  }
}

}  // namespace
}  // namespace hrt
