// The -o name of `hrt render`: which kind of file it is, and for numbered frames where the frame
// number goes. The name is the user's text, never a printf format: only %d, %Nd and %0Nd are
// placeholders (one at most), %% is a percent sign, and any other % is an error.
#pragma once

#include <cstddef>
#include <string>

#include "hrt/error.hpp"

namespace hrt::cli {

struct OutputName {
  enum class Kind { Png, Gif };
  Kind kind = Kind::Png;
  bool numbered = false;     // holds a frame-number placeholder
  std::string before, after; // the text around the placeholder (%% already made %)
  int width = 0;             // of the number; 0: as wide as it needs
  bool zeroPad = false;

  // The file name of the n-th frame (a numbered name) or the name itself.
  std::string forFrame(size_t n) const;
};

// Errors: a % that is not a placeholder, two placeholders, a name that does not end in .png or
// .gif (any case), a numbered .gif.
Result<OutputName> parseOutputName(const std::string& name);

}  // namespace hrt::cli
