// A rendered image written as a PNG, atomically (a crash never leaves half a file).
#pragma once

#include <string>

#include "hrt/error.hpp"
#include "hrt/render.hpp"

namespace hrt::tools {

Status writePng(const RasterImage& image, const std::string& path);

}  // namespace hrt::tools
