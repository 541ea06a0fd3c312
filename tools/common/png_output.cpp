// RasterImage → PNG file (png_output.hpp).
#include "png_output.hpp"

#include "hrt/atomic_write.hpp"

namespace hrt::tools {

Status writePng(const RasterImage& image, const std::string& path) {
  Result<std::string> png = encodePng(image);
  if (!png) return png.error();
  return writeFileAtomically(path, *png);
}

}  // namespace hrt::tools
