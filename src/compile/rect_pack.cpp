// stb_rect_pack, compiled once for the compiler (loose-sprite packing, texture pages).
#include <algorithm>
#include <cstring>
#include <numeric>
#include <vector>

namespace {

// stb_rect_pack sorts with qsort, which is not stable: equal-sized rectangles could land in
// different places with different C libraries. A stable sort makes packing deterministic.
void stableSort(void* base, size_t count, size_t size, int (*compare)(const void*, const void*)) {
  auto* bytes = static_cast<unsigned char*>(base);
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return compare(bytes + a * size, bytes + b * size) < 0;
  });
  std::vector<unsigned char> sorted(count * size);
  for (size_t i = 0; i < count; ++i) std::memcpy(&sorted[i * size], bytes + order[i] * size, size);
  if (count != 0) std::memcpy(bytes, sorted.data(), count * size);
}

}  // namespace

#define STBRP_SORT stableSort
#define STB_RECT_PACK_IMPLEMENTATION
// stb_rect_pack.h is a system header here (-isystem): its warnings are not ours.
#include <stb_rect_pack.h>
