// The model stores channel values, frames and rates in single precision, as the reference does.
// Readers reject NaN and infinity; a finite double beyond float's range saturates instead of being
// converted (which C++ leaves undefined).
#pragma once

#include <algorithm>
#include <limits>

namespace hrt::compile {

inline float toFloat(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(v, -kMax, kMax));
}

}  // namespace hrt::compile
