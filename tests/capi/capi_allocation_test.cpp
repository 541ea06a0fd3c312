// The C API adds no allocation per frame to what hrt::ClipInstance does: the same frames played
// through hrt.h and through ClipInstance, after warm-up, allocate equally often (never). And a
// sheet's size query followed by the fill decodes once.
//   capi_allocation_test DEMO_FOLDER   (exit 77: skipped, allocation counting is off under ASan)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "hrt/hrt.h"
#include "hrt/hrt_import.h"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"

namespace {

constexpr double kStep = 1.0 / 60;
constexpr int kWarmUp = 120, kMeasured = 240;   // Hop_Walk loops every 40 steps

bool ok(hrt_status s) {
  if (s != HRT_OK) std::fprintf(stderr, "capi_allocation_test: %s\n", hrt_last_error());
  return s == HRT_OK;
}

// One frame through the C API: update, draw data, bounds, hull, a locator, the skeleton overlay's data.
bool frameC(hrt_instance* in) {
  const hrt_event* events;
  size_t count;
  hrt_draw_data draw;
  hrt_bounds bounds;
  const hrt_point* hull;
  size_t hullCount;
  hrt_locator hand;
  const hrt_joint* joints;
  const hrt_bone* bones;
  return ok(hrt_instance_update(in, kStep, &events, &count)) && ok(hrt_instance_draw_data(in, &draw)) &&
         ok(hrt_instance_bounds(in, &bounds)) && ok(hrt_instance_convex_hull(in, &hull, &hullCount)) &&
         ok(hrt_instance_locator(in, "Hop_Hand_R", &hand)) && ok(hrt_instance_skeleton(in, &joints, &count)) &&
         ok(hrt_instance_bones(in, &bones, &count));
}

// The same frame through ClipInstance.
void frameCpp(hrt::ClipInstance& in, std::vector<hrt::Vec2>& hull) {
  in.update(kStep);
  in.drawData();
  in.bounds();
  in.convexHull(hull);
  in.locator("Hop_Hand_R");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  if (!hrt::cli::countingAllocations()) {
    std::puts("capi_allocation_test skipped: allocation counting is disabled under AddressSanitizer");
    return 77;
  }
  hrt_project* project = nullptr;
  hrt_instance* instance = nullptr;
  uint32_t prop = 0;
  if (!ok(hrt_import_open(argv[1], nullptr, &project)) || !ok(hrt_instance_create(project, &instance)) ||
      !ok(hrt_instance_play(instance, "Hop_Walk", nullptr)) ||
      !ok(hrt_instance_attach_prop(instance, "Hop_Props", "Hop_Balloon", "Hop_Hand_R", nullptr, &prop)) ||
      !ok(hrt_instance_play_prop(instance, prop, nullptr))) {
    return 1;
  }
  for (int i = 0; i < kWarmUp; ++i) {
    if (!frameC(instance)) return 1;
  }
  long before = hrt::cli::allocationCount();
  for (int i = 0; i < kMeasured; ++i) frameC(instance);
  const long viaC = hrt::cli::allocationCount() - before;

  // Asking a sheet's size and then filling a buffer decodes once: the fill only copies what the
  // query decoded. A fill on its own decodes anew.
  int32_t w = 0, h = 0;
  if (hrt_project_sheet_pixels(project, 0, nullptr, 0, &w, &h) != HRT_ERROR_BUFFER_TOO_SMALL || w <= 0 || h <= 0) return 1;
  std::vector<uint8_t> pixels(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  before = hrt::cli::allocationCount();
  if (!ok(hrt_project_sheet_pixels(project, 0, pixels.data(), pixels.size(), &w, &h))) return 1;
  const long fillAfterQuery = hrt::cli::allocationCount() - before;
  const std::vector<uint8_t> first = pixels;
  std::fill(pixels.begin(), pixels.end(), uint8_t{0});
  before = hrt::cli::allocationCount();
  if (!ok(hrt_project_sheet_pixels(project, 0, pixels.data(), pixels.size(), &w, &h))) return 1;
  const long fillAlone = hrt::cli::allocationCount() - before;
  std::printf("sheet pixels: %ld allocations filling after a size query, %ld filling alone\n", fillAfterQuery, fillAlone);
  if (fillAfterQuery != 0 || fillAlone == 0 || pixels != first) return 1;
  hrt_instance_destroy(instance);
  hrt_project_release(project);

  auto loaded = hrt::loadProject(argv[1]);
  if (!loaded) return 1;
  hrt::ClipInstance cpp(loaded->project);
  std::vector<hrt::Vec2> hull;
  if (!cpp.play("Hop_Walk")) return 1;
  auto attached = cpp.attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  if (!attached || !cpp.playProp(*attached, {})) return 1;
  for (int i = 0; i < kWarmUp; ++i) frameCpp(cpp, hull);
  before = hrt::cli::allocationCount();
  for (int i = 0; i < kMeasured; ++i) frameCpp(cpp, hull);
  const long viaCpp = hrt::cli::allocationCount() - before;

  std::printf("allocations in %d frames after warm-up: C API %ld, ClipInstance %ld\n", kMeasured, viaC, viaCpp);
  return viaC == viaCpp && viaC == 0 ? 0 : 1;
}
