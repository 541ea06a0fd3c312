// The world → pixel mapping of a view: a world rectangle (y up) stretched over a whole image.
#include "hrt/render.hpp"

namespace hrt {

// world (x0, y1) → pixel (0, 0) and (x1, y0) → (width, height); x and y scale independently.
// A rectangle with no extent on an axis maps that axis to the image's centre line.
Affine viewTransform(double x0, double y0, double x1, double y1, int32_t width, int32_t height) {
  Affine m;
  m.b = 0;
  m.c = 0;
  if (x1 != x0) {
    m.a = width / (x1 - x0);
    m.tx = -x0 * m.a;
  } else {
    m.a = 0;
    m.tx = width * 0.5;
  }
  if (y1 != y0) {
    m.d = -height / (y1 - y0);
    m.ty = -y1 * m.d;
  } else {
    m.d = 0;
    m.ty = height * 0.5;
  }
  return m;
}

}  // namespace hrt
