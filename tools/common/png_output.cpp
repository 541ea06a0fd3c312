// RasterImage → PNG file (png_output.hpp).
#include "png_output.hpp"

#include "io/atomic_write.hpp"
#include "image/png.hpp"

namespace hrt::tools {

Status writePng(const RasterImage& image, const std::string& path) {
  image::Image out{image.width, image.height, image.rgba};
  Result<std::string> png = image::encodePng(out);
  if (!png) return png.error();
  return io::writeFileAtomically(path, *png);
}

}  // namespace hrt::tools
