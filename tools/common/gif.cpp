// GIF89a encoder: palette selection (exact or median cut), LZW compression, animation blocks.
#include "gif.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hrt::tools {

namespace {

constexpr uint32_t kTransparentKey = 0x01000000u;   // outside the 24-bit RGB range

using ColourCount = GifColourCount;

// The colours of a frame: one key per pixel (0xRRGGBB or kTransparentKey).
std::vector<uint32_t> frameKeys(const RasterImage& image, bool& anyTransparent) {
  const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  std::vector<uint32_t> keys(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = &image.rgba[i * 4];
    const uint32_t a = p[3];
    if (a < 128) {
      keys[i] = kTransparentKey;
      anyTransparent = true;
      continue;
    }
    uint32_t rgb = 0;
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t c = a == 255 ? p[k] : std::min<uint32_t>(255, (p[k] * 255u + a / 2) / a);
      rgb = rgb << 8 | c;
    }
    keys[i] = rgb;
  }
  return keys;
}

// Distinct opaque colours of `keys`, sorted by value, with their pixel counts.
std::vector<ColourCount> histogram(const std::vector<uint32_t>& keys) {
  std::vector<uint32_t> sorted;
  sorted.reserve(keys.size());
  for (uint32_t k : keys) {
    if (k != kTransparentKey) sorted.push_back(k);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<ColourCount> out;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    out.push_back({sorted[i], static_cast<uint64_t>(j - i)});
    i = j;
  }
  return out;
}

std::vector<ColourCount> mergeHistograms(const std::vector<ColourCount>& a, const std::vector<ColourCount>& b) {
  std::vector<ColourCount> out;
  out.reserve(a.size() + b.size());
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].rgb < b[j].rgb)) {
      out.push_back(a[i++]);
    } else if (i == a.size() || b[j].rgb < a[i].rgb) {
      out.push_back(b[j++]);
    } else {
      out.push_back({a[i].rgb, a[i].count + b[j].count});
      ++i;
      ++j;
    }
  }
  return out;
}

inline uint32_t channel(uint32_t rgb, size_t c) { return (rgb >> (16 - 8 * c)) & 0xFFu; }

// A palette for the colours of `hist` (sorted), with at most `capacity` entries, and for each
// colour of `hist` its palette index.
struct Palette {
  std::vector<uint32_t> colours;      // 0xRRGGBB
  std::vector<uint8_t> indexOfColour; // parallel to the histogram
};

Palette buildPalette(const std::vector<ColourCount>& hist, size_t capacity) {
  Palette pal;
  pal.indexOfColour.resize(hist.size());
  if (hist.size() <= capacity) {   // exact
    for (size_t i = 0; i < hist.size(); ++i) {
      pal.colours.push_back(hist[i].rgb);
      pal.indexOfColour[i] = static_cast<uint8_t>(i);
    }
    return pal;
  }

  // Median cut: split the box with the widest channel range at the pixel-weighted median of that
  // channel until there are `capacity` boxes. Every choice is ordered by value, so deterministic.
  struct Item {
    uint32_t rgb;
    uint64_t count;
    uint32_t source;   // index in hist
  };
  std::vector<Item> items(hist.size());
  for (size_t i = 0; i < hist.size(); ++i) items[i] = {hist[i].rgb, hist[i].count, static_cast<uint32_t>(i)};
  struct Box {
    size_t begin, end;
    size_t widest;       // channel with the largest range
    uint32_t range;      // that range
    uint64_t pixels;
  };
  auto measure = [&](size_t begin, size_t end) {
    std::array<uint32_t, 3> lo{255, 255, 255}, hi{0, 0, 0};
    uint64_t pixels = 0;
    for (size_t i = begin; i < end; ++i) {
      for (size_t c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], channel(items[i].rgb, c));
        hi[c] = std::max(hi[c], channel(items[i].rgb, c));
      }
      pixels += items[i].count;
    }
    Box box{begin, end, 0, 0, pixels};
    for (size_t c = 0; c < 3; ++c) {
      if (hi[c] - lo[c] > box.range) {
        box.range = hi[c] - lo[c];
        box.widest = c;
      }
    }
    return box;
  };
  std::vector<Box> boxes{measure(0, items.size())};
  while (boxes.size() < capacity) {
    size_t pick = boxes.size();
    for (size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].end - boxes[b].begin < 2) continue;
      if (pick == boxes.size() || boxes[b].range > boxes[pick].range ||
          (boxes[b].range == boxes[pick].range && boxes[b].pixels > boxes[pick].pixels)) {
        pick = b;
      }
    }
    if (pick == boxes.size()) break;   // every box holds one colour
    const Box box = boxes[pick];
    const size_t c = box.widest;
    std::sort(items.begin() + static_cast<std::ptrdiff_t>(box.begin), items.begin() + static_cast<std::ptrdiff_t>(box.end),
              [c](const Item& x, const Item& y) {
                const uint32_t cx = channel(x.rgb, c), cy = channel(y.rgb, c);
                return cx != cy ? cx < cy : x.rgb < y.rgb;
              });
    // First split point where the lower half holds at least half the pixels, leaving both halves
    // non-empty.
    uint64_t acc = 0;
    size_t split = box.begin + 1;
    for (size_t i = box.begin; i + 1 < box.end; ++i) {
      acc += items[i].count;
      split = i + 1;
      if (2 * acc >= box.pixels) break;
    }
    boxes[pick] = measure(box.begin, split);
    boxes.push_back(measure(split, box.end));
  }
  for (size_t b = 0; b < boxes.size(); ++b) {
    std::array<uint64_t, 3> sum{0, 0, 0};
    for (size_t i = boxes[b].begin; i < boxes[b].end; ++i) {
      for (size_t c = 0; c < 3; ++c) sum[c] += channel(items[i].rgb, c) * items[i].count;
      pal.indexOfColour[items[i].source] = static_cast<uint8_t>(b);
    }
    uint32_t rgb = 0;
    for (size_t c = 0; c < 3; ++c) {
      rgb = rgb << 8 | static_cast<uint32_t>((sum[c] + boxes[b].pixels / 2) / boxes[b].pixels);
    }
    pal.colours.push_back(rgb);
  }
  return pal;
}

// Palette indices of a frame's pixels.
std::vector<uint8_t> mapPixels(const std::vector<uint32_t>& keys, const std::vector<ColourCount>& hist,
                               const std::vector<uint8_t>& indexOfColour, uint8_t transparentIndex) {
  std::vector<uint8_t> out(keys.size());
  uint32_t lastKey = kTransparentKey;
  uint8_t last = transparentIndex;
  for (size_t i = 0; i < keys.size(); ++i) {
    const uint32_t k = keys[i];
    if (k != lastKey) {
      lastKey = k;
      if (k == kTransparentKey) {
        last = transparentIndex;
      } else {
        const auto it = std::lower_bound(hist.begin(), hist.end(), k,
                                         [](const ColourCount& c, uint32_t v) { return c.rgb < v; });
        last = indexOfColour[static_cast<size_t>(it - hist.begin())];
      }
    }
    out[i] = last;
  }
  return out;
}

void put16(std::string& out, uint32_t v) {
  out.push_back(static_cast<char>(v & 0xFFu));
  out.push_back(static_cast<char>((v >> 8) & 0xFFu));
}

// Bits needed for a colour table of `entries` colours: 1…8 (a table holds 2^bits entries).
int tableBits(size_t entries) {
  int bits = 1;
  while ((size_t{1} << bits) < entries) ++bits;
  return bits;
}

void putColourTable(std::string& out, const std::vector<uint32_t>& colours, int bits) {
  const size_t size = size_t{1} << bits;
  for (size_t i = 0; i < size; ++i) {
    const uint32_t rgb = i < colours.size() ? colours[i] : 0;
    out.push_back(static_cast<char>((rgb >> 16) & 0xFFu));
    out.push_back(static_cast<char>((rgb >> 8) & 0xFFu));
    out.push_back(static_cast<char>(rgb & 0xFFu));
  }
}

// LZW-compressed image data (GIF flavour: LSB-first codes of 3…12 bits, clear code first, a clear
// code whenever the table fills, end-of-information last), as data sub-blocks with terminator.
class LzwEncoder {
 public:
  explicit LzwEncoder(int minCodeSize)
      : minCodeSize_(minCodeSize), clear_(1u << minCodeSize), keys_(kHashSize), codes_(kHashSize), stamps_(kHashSize, 0) {}

  std::string encode(const std::vector<uint8_t>& pixels) {
    bytes_.clear();
    bitBuffer_ = 0;
    bitCount_ = 0;
    reset();
    emit(clear_);
    if (pixels.empty()) {
      emit(clear_ + 1);
      return finish();
    }
    uint32_t current = pixels[0];
    for (size_t i = 1; i < pixels.size(); ++i) {
      const uint32_t k = pixels[i];
      const uint32_t key = current << 8 | k;
      size_t slot = hash(key);
      bool found = false;
      while (stamps_[slot] == stamp_) {
        if (keys_[slot] == key) {
          found = true;
          break;
        }
        slot = (slot + 1) & (kHashSize - 1);
      }
      if (found) {
        current = codes_[slot];
        continue;
      }
      emit(current);
      stamps_[slot] = stamp_;
      keys_[slot] = key;
      codes_[slot] = static_cast<uint16_t>(next_);
      // The decoder reads the next code with one bit more once the code just assigned needs it.
      if (next_ >= (1u << codeSize_) && codeSize_ < 12) ++codeSize_;
      ++next_;
      if (next_ == 4096) {   // table full: start over
        emit(clear_);
        reset();
      }
      current = k;
    }
    emit(current);
    // The decoder adds a table entry after that last code, and may widen its codes with it.
    // (Right after a clear code it adds none, but then next_ is clear + 2, never a power of two.)
    if (next_ == (1u << codeSize_) && codeSize_ < 12) ++codeSize_;
    emit(clear_ + 1);
    return finish();
  }

 private:
  static constexpr size_t kHashSize = 1 << 14;   // ≥ 4× the 4096 codes

  static size_t hash(uint32_t key) { return static_cast<size_t>((key * 2654435761u) >> 18) & (kHashSize - 1); }

  void reset() {
    codeSize_ = minCodeSize_ + 1;
    next_ = clear_ + 2;
    ++stamp_;
  }

  void emit(uint32_t code) {
    bitBuffer_ |= static_cast<uint64_t>(code) << bitCount_;
    bitCount_ += codeSize_;
    while (bitCount_ >= 8) {
      bytes_.push_back(static_cast<uint8_t>(bitBuffer_ & 0xFFu));
      bitBuffer_ >>= 8;
      bitCount_ -= 8;
    }
  }

  std::string finish() {
    if (bitCount_ > 0) bytes_.push_back(static_cast<uint8_t>(bitBuffer_ & 0xFFu));
    std::string out;
    out.reserve(bytes_.size() + bytes_.size() / 255 + 2);
    out.push_back(static_cast<char>(minCodeSize_));
    for (size_t i = 0; i < bytes_.size(); i += 255) {
      const size_t n = std::min<size_t>(255, bytes_.size() - i);
      out.push_back(static_cast<char>(n));
      out.append(reinterpret_cast<const char*>(bytes_.data() + i), n);
    }
    out.push_back('\0');
    return out;
  }

  int minCodeSize_;
  uint32_t clear_;
  int codeSize_ = 0;
  uint32_t next_ = 0;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> keys_;
  std::vector<uint16_t> codes_;
  std::vector<uint32_t> stamps_;
  std::vector<uint8_t> bytes_;
  uint64_t bitBuffer_ = 0;
  int bitCount_ = 0;
};

}  // namespace

namespace {

Status checkFrame(const RasterImage& frame, int32_t width, int32_t height, size_t index) {
  if (frame.width != width || frame.height != height) {
    return makeError(ErrorCode::InvalidArgument, "gif", 0, "frame " + std::to_string(index) + " is not " + std::to_string(width) + "x" +
                                   std::to_string(height) + " like the first");
  }
  if (frame.rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
    return makeError(ErrorCode::InvalidArgument, "gif", 0, "frame " + std::to_string(index) + " has the wrong number of pixel bytes");
  }
  return {};
}

}  // namespace

void GifColours::add(const RasterImage& frame) {
  bool transparent = false;
  const std::vector<uint32_t> keys = frameKeys(frame, transparent);
  anyTransparent_ = anyTransparent_ || transparent;
  if (all_.size() <= 256) all_ = mergeHistograms(all_, histogram(keys));   // only needed while it may fit
}

bool GifColours::fitOnePalette() const { return all_.size() + (anyTransparent_ ? 1 : 0) <= 256; }

Result<GifEncoder> GifEncoder::begin(int32_t width, int32_t height, const GifColours& colours, int delayCentiseconds,
                                     bool loop, std::string& out) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535) {
    return makeError(ErrorCode::InvalidArgument, "gif", 0, "frame size " + std::to_string(width) + "x" + std::to_string(height) +
                                   " is outside 1…65535");
  }
  GifEncoder e;
  e.width_ = width;
  e.height_ = height;
  e.delay_ = static_cast<uint32_t>(std::clamp(delayCentiseconds, 0, 65535));
  e.global_ = colours.fitOnePalette();
  e.anyTransparent_ = colours.anyTransparent_;
  if (e.global_) e.allColours_ = colours.all_;

  out += "GIF89a";
  put16(out, static_cast<uint32_t>(width));
  put16(out, static_cast<uint32_t>(height));
  if (e.global_) {
    Palette palette = buildPalette(e.allColours_, 256);
    e.globalColours_ = std::move(palette.colours);
    e.globalIndexOfColour_ = std::move(palette.indexOfColour);
    e.globalBits_ = tableBits(std::max<size_t>(2, e.globalColours_.size() + (e.anyTransparent_ ? 1 : 0)));
    out.push_back(static_cast<char>(0x80 | 0x70 | (e.globalBits_ - 1)));   // global table, 8-bit colour
  } else {
    out.push_back(static_cast<char>(0x70));
  }
  out.push_back('\0');   // background colour index
  out.push_back('\0');   // pixel aspect ratio: unspecified
  if (e.global_) putColourTable(out, e.globalColours_, e.globalBits_);

  if (loop) {   // NETSCAPE2.0 application extension: repeat forever
    out += "\x21\xFF\x0B" "NETSCAPE2.0" "\x03\x01";
    put16(out, 0);
    out.push_back('\0');
  }
  return e;
}

Status GifEncoder::addFrame(const RasterImage& frame, std::string& out) {
  if (Status s = checkFrame(frame, width_, height_, frames_); !s) return s;
  ++frames_;
  bool transparent = false;
  const std::vector<uint32_t> keys = frameKeys(frame, transparent);
  if (transparent && !anyTransparent_) {
    return makeError(ErrorCode::Internal, "gif", 0, "frame " + std::to_string(frames_ - 1) + " has transparent pixels the colours gathered for the GIF did not");
  }
  Palette local;
  std::vector<ColourCount> localHist;
  const std::vector<uint32_t>* colours = &globalColours_;
  const std::vector<uint8_t>* indexOfColour = &globalIndexOfColour_;
  const std::vector<ColourCount>* hist = &allColours_;
  int bits = globalBits_;
  if (!global_) {
    localHist = histogram(keys);
    local = buildPalette(localHist, transparent ? 255 : 256);
    colours = &local.colours;
    indexOfColour = &local.indexOfColour;
    hist = &localHist;
    bits = tableBits(std::max<size_t>(2, local.colours.size() + (transparent ? 1 : 0)));
  }
  const auto transparentIndex = static_cast<uint8_t>(colours->size() < 256 ? colours->size() : 255);

  // Graphic control extension: disposal, delay, transparency. With transparency anywhere, each
  // frame replaces the previous one instead of being drawn over it.
  const uint8_t disposal = anyTransparent_ ? 2 : 1;
  out += "\x21\xF9\x04";
  out.push_back(static_cast<char>(disposal << 2 | (transparent ? 1 : 0)));
  put16(out, delay_);
  out.push_back(static_cast<char>(transparent ? transparentIndex : 0));
  out.push_back('\0');

  // Image descriptor (whole canvas), local colour table when needed.
  out.push_back('\x2C');
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<uint32_t>(width_));
  put16(out, static_cast<uint32_t>(height_));
  if (global_) {
    out.push_back('\0');
  } else {
    out.push_back(static_cast<char>(0x80 | (bits - 1)));
    putColourTable(out, local.colours, bits);
  }

  const std::vector<uint8_t> indices = mapPixels(keys, *hist, *indexOfColour, transparentIndex);
  LzwEncoder lzw(std::max(2, bits));
  out += lzw.encode(indices);
  return {};
}

void GifEncoder::finish(std::string& out) { out.push_back('\x3B'); }   // trailer

Result<std::string> encodeGif(std::span<const RasterImage> frames, int delayCentiseconds, bool loop) {
  if (frames.empty()) return makeError(ErrorCode::InvalidArgument, "gif", 0, "no frames to encode");
  for (size_t f = 0; f < frames.size(); ++f) {
    if (Status s = checkFrame(frames[f], frames[0].width, frames[0].height, f); !s) return s.error();
  }
  GifColours colours;
  for (const RasterImage& frame : frames) colours.add(frame);
  std::string out;
  Result<GifEncoder> encoder = GifEncoder::begin(frames[0].width, frames[0].height, colours, delayCentiseconds, loop, out);
  if (!encoder) return encoder.error();
  for (const RasterImage& frame : frames) {
    if (Status s = encoder->addFrame(frame, out); !s) return s.error();
  }
  encoder->finish(out);
  return out;
}

}  // namespace hrt::tools
