// RasterImage → PNG file (png_output.hpp).
#include "png_output.hpp"

#include "io/atomic_write.hpp"
#include "io/png.hpp"

namespace hrt::tools {

Status writePng(const RasterImage& image, const std::string& path) {
  io::Image out{image.width, image.height, image.rgba};
  Result<std::string> png = io::encodePng(out);
  if (!png) return png.error();
  return io::writeFileAtomically(path, *png);
}

}  // namespace hrt::tools
