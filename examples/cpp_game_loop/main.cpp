// cpp_game_loop: a character played in a fixed-step game loop. The simulation runs at 60 Hz
// whatever the rendering frame times are (here a made-up, uneven sequence), the instance is
// advanced once per step, its events are handled and its draw data is "submitted" each frame.
//   usage: cpp_game_loop EXPORT [CLIP [SECONDS]]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <hrt/load.hpp>
#include <hrt/playback.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cpp_game_loop EXPORT [CLIP [SECONDS]]\n");
    return 2;
  }
  hrt::Result<hrt::LoadedProject> loaded = hrt::loadProject(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "cpp_game_loop: %s\n", loaded.error().toString().c_str());
    return 1;
  }
  const hrt::Project& project = *loaded->project;
  std::string clip = argc > 2 ? argv[2] : "";
  for (const hrt::Clip& c : project.clips) {
    if (clip.empty() && c.kind == hrt::ClipKind::Stage) clip = std::string(project.str(c.name));
  }
  const double seconds = argc > 3 ? std::atof(argv[3]) : 2.0;

  // Textures an engine would upload once: one per sheet (a file on disk or decodable pixels).
  for (hrt::Index s = 0; s < project.sheets.size(); ++s) {
    const hrt::Sheet& sheet = project.sheets[s];
    std::printf("texture %u: %dx%d (%.*s)\n", s, sheet.width, sheet.height, int(sheet.resolution.size),
                project.str(sheet.resolution).data());
  }

  hrt::ClipInstance instance(loaded->project);   // shares ownership: the project lives as long
  if (hrt::Status played = instance.play(clip); !played) {
    std::fprintf(stderr, "cpp_game_loop: %s\n", played.error().toString().c_str());
    return 1;
  }

  constexpr double kStep = 1.0 / 60.0;
  const double frameTimes[] = {0.016, 0.021, 0.012, 0.033, 0.017};   // what the display gives us
  double accumulator = 0, gameTime = 0;
  size_t drawnFrames = 0, triangles = 0;
  for (size_t frame = 0; gameTime < seconds; ++frame) {
    accumulator += frameTimes[frame % std::size(frameTimes)];
    while (accumulator >= kStep) {   // fixed-rate simulation
      accumulator -= kStep;
      gameTime += kStep;
      for (const hrt::PlaybackEvent& e : instance.update(kStep)) {
        const double at = gameTime - e.secondsAgo;
        if (e.type == hrt::EventType::Sound) {
          const std::string_view path = hrt::soundFilePath(project, e.sound);   // no allocation
          const std::string_view shown = path.empty() ? std::string_view("(in archive)") : path;
          std::printf("%.4f s: sound %.*s at frame %g\n", at, int(shown.size()), shown.data(), e.frame);
        } else {
          static const char* const names[] = {"started", "looped", "ended", "sound", "marker"};
          const std::string_view name = instance.clipName(e.clip);
          std::printf("%.4f s: clip %s at frame %g (%.*s)\n", at, names[static_cast<int>(e.type)], e.frame,
                      int(name.size()), name.data());
        }
      }
    }
    // Render: one draw call per batch (texture = batch.sheet, mask from batch.mask / matteRect).
    const hrt::DrawData& draw = instance.drawData();
    for (const hrt::RenderBatch& batch : draw.batches) triangles += batch.indexCount / 3;
    ++drawnFrames;
  }
  const hrt::Bounds bounds = instance.bounds();
  std::printf("%zu frames drawn, %zu triangles in all; last frame %.3f, bounds %.1f %.1f %.1f %.1f\n", drawnFrames,
              triangles, instance.frame(), bounds.x0, bounds.y0, bounds.x1, bounds.y1);
  return 0;
}
