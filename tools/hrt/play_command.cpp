// hrt play: runs a ClipInstance for some seconds at a game's update rate and prints its events,
// for checking sound timing, loops and queues without a game.
#include <cmath>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "hrt/playback.hpp"
#include "load_or_report.hpp"

namespace hrt::cli {

namespace {

struct PlayArgs {
  std::string input, clip, mode = "loop", range;
  std::vector<std::string> then;   // clips queued after it
  std::vector<double> markers;     // marker frames (their id is the frame)
  uint32_t passes = 0;
  bool reverse = false, wholeFrames = false, json = false;
  double seconds = 2, rate = 60, speed = 1, fps = 0;
};


const char* eventName(EventType t) {
  switch (t) {
    case EventType::ClipStarted: return "started";
    case EventType::ClipLooped: return "looped";
    case EventType::ClipEnded: return "ended";
    case EventType::Sound: return "sound";
    case EventType::Marker: return "marker";
  }
  return "?";
}

// A frame to three decimals, cut rather than rounded: the end of a pass is lastFrame + 1 − 1/4096
// (docs/playback.md), which rounding would print as the frame after the last.
double shownFrame(double frame) { return std::floor(frame * 1000 + 1e-6) / 1000; }

Result<PlayOptions> playOptions(const PlayArgs& args) {
  PlayOptions o;
  if (args.mode == "once") o.mode = PlayMode::Once;
  else if (args.mode == "loop") o.mode = PlayMode::Loop;
  else if (args.mode == "pingpong") o.mode = PlayMode::PingPong;
  else if (args.mode == "static") o.mode = PlayMode::Static;
  else return runtimeError(ErrorCode::InvalidArgument, "--mode expects once, loop, pingpong or static, got '" + args.mode + "'");
  o.passes = args.passes;
  o.reverse = args.reverse;
  o.speed = args.speed;
  o.frameRate = args.fps;
  o.wholeFrames = args.wholeFrames;
  if (!args.range.empty()) {
    const size_t dots = args.range.find("..");
    try {
      if (dots == std::string::npos) throw std::invalid_argument("no ..");
      o.firstFrame = std::stod(args.range.substr(0, dots));
      o.lastFrame = std::stod(args.range.substr(dots + 2));
    } catch (const std::exception&) {
      return runtimeError(ErrorCode::InvalidArgument, "--range expects FIRST..LAST, got '" + args.range + "'");
    }
  }
  return o;
}

int runPlay(const PlayArgs& args) {
  LoadOptions load;   // only the clips it plays are read from an export (an unknown name lists them)
  load.clips.push_back(args.clip);
  load.clips.insert(load.clips.end(), args.then.begin(), args.then.end());
  auto loaded = loadOrReport(args.input, load);
  if (!loaded) return kExitFailure;
  const Project& project = *loaded->project;
  auto options = playOptions(args);
  if (!options) {
    std::fprintf(stderr, "hrt: error: %s\n", options.error().message.c_str());
    return kExitFailure;
  }
  if (!(args.rate > 0) || !(args.seconds >= 0) || args.seconds > 3600) {
    std::fprintf(stderr, "hrt: error: --rate must be positive and --seconds within 0 … 3600\n");
    return kExitFailure;
  }
  ClipInstance inst(loaded->project);
  for (double frame : args.markers) inst.addMarker(project.findClip(args.clip), frame, static_cast<uint32_t>(frame));
  Status s = inst.play(args.clip, *options);
  for (size_t k = 0; s && k < args.then.size(); ++k) s = inst.queue(args.then[k]);
  if (!s) {
    std::fprintf(stderr, "hrt: error: %s: %s\n", args.input.c_str(), s.error().message.c_str());
    return kExitFailure;
  }

  nlohmann::json events = nlohmann::json::array();
  const double dt = 1.0 / args.rate;
  const auto steps = static_cast<long>(args.seconds * args.rate + 0.5);
  if (!args.json) std::printf("%9s  %-8s %-8s %-24s %s\n", "time (s)", "frame", "event", "clip", "detail");
  for (long i = 1; i <= steps; ++i) {
    for (const PlaybackEvent& e : inst.update(dt)) {
      const double t = double(i) * dt - e.secondsAgo;
      const std::string clip(inst.clipName(e.clip));
      std::string detail;
      if (e.type == EventType::Sound) {
        const std::string_view file = soundFilePath(project, e.sound);
        detail = std::string(file.empty() ? project.str(project.sounds[e.sound].path) : file);
        if (e.soundOffset > 0) detail += " (from " + std::to_string(e.soundOffset) + " s in)";
      } else if (e.type == EventType::Marker) {
        detail = "marker " + std::to_string(e.marker);
      }
      if (args.json) {
        events.push_back({{"time", t}, {"frame", e.frame}, {"event", eventName(e.type)}, {"clip", clip},
                          {"detail", detail}});
      } else {
        std::printf("%9.4f  %-8.3f %-8s %-24s %s\n", t, shownFrame(e.frame), eventName(e.type), clip.c_str(), detail.c_str());
      }
    }
  }
  if (args.json) {
    std::printf("%s\n", nlohmann::json{{"events", events}, {"final_frame", inst.frame()},
                                        {"final_clip", inst.clipName(inst.clip())}}
                            .dump()
                            .c_str());
  } else {
    std::printf("after %.3f s: %s at frame %.3f%s\n", double(steps) * dt,
                std::string(inst.clipName(inst.clip())).c_str(), shownFrame(inst.frame()),
                inst.playing() ? "" : " (ended)");
  }
  return kExitOk;
}

const RegisterCommand kPlay{{60, "play", "Play a clip as a game would and print its events with their times", [](CLI::App& cmd) {
  auto args = std::make_shared<PlayArgs>();
  addExportArgument(cmd, args->input);
  addClipOption(cmd, args->clip, "stage clip name")->required();
  cmd.add_option("--then", args->then, "clip queued after it (repeatable)");
  cmd.add_option("--seconds", args->seconds, "how long to play (default 2)");
  cmd.add_option("--rate", args->rate, "game updates per second (default 60)");
  cmd.add_option("--mode", args->mode, "once, loop, pingpong or static (default loop)");
  cmd.add_option("--passes", args->passes, "loop / ping-pong passes (default 0: forever)");
  cmd.add_flag("--reverse", args->reverse, "first pass backwards");
  cmd.add_option("--range", args->range, "frames FIRST..LAST");
  cmd.add_option("--speed", args->speed, "time multiplier (default 1)");
  addFpsOption(cmd, args->fps);
  cmd.add_flag("--whole-frames", args->wholeFrames, "floor frames as Toon Boom's Unity plugin");
  cmd.add_option("--marker", args->markers, "a marker at this frame of --clip (repeatable)");
  addJsonFlag(cmd, args->json, "print the events as JSON");
  return std::function<int()>([args] { return runPlay(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
