// Shared by the hrt_bench programs: where the exports are, and the registration entry points
// (bench/main.cpp calls them before running, so that benchmarks can depend on what is on disk).
#pragma once

#include <string>

namespace hrt::bench {

// The sample exports (../shared/samples beside the repository); may be absent.
inline std::string samplesDir() { return HRT_SOURCE_DIR "/../shared/samples"; }
// The project's own demo export.
inline std::string demoDir() { return HRT_SOURCE_DIR "/examples/demo"; }

void registerLoadBenchmarks();   // load_bench.cpp
void registerEvalBenchmarks();   // eval_bench.cpp
void registerRenderBenchmarks(); // render_bench.cpp
void registerLooseSpriteBenchmarks();   // loose_sprites_bench.cpp
void registerNewInstanceBenchmarks();   // new_instance_bench.cpp

}  // namespace hrt::bench
