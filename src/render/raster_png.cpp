// A rendered image as PNG bytes (hrt/render.hpp), through the runtime's PNG encoder.
#include "hrt/render.hpp"

#include "image/png.hpp"

namespace hrt {

Result<std::string> encodePng(const RasterImage& image) {
  return image::encodePng(image.width, image.height, image.rgba);
}

}  // namespace hrt
