// hrt render: frames of a clip drawn by the software rasteriser, to PNG files, a GIF or a contact
// sheet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "commands.hpp"
#include "hrt/convert.hpp"
#include "hrt/render.hpp"
#include "hrt/atomic_write.hpp"
#include "gif.hpp"
#include "load_or_report.hpp"
#include "output_name.hpp"
#include "png_output.hpp"
#include "progress.hpp"
#include "render_framing.hpp"
#include "text_label.hpp"
#include "report/pose_report.hpp"

namespace hrt::cli {

namespace {

struct RenderArgs {
  std::string input, clip, frame, frames, resolution, size, view, background = "transparent", output,
      contactSheet;
  std::vector<std::string> skins;
  int step = 20;
  double fps = 0;
  uint32_t maxTextureSide = 0;
};


int fail(const std::string& message) {
  Progress::clearShown();
  std::fprintf(stderr, "hrt: error: %s\n", message.c_str());
  return kExitFailure;
}

std::string frameText(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}

// Evaluates, builds and rasterises frames into an image it keeps, so that the memory of a render
// does not grow with the number of frames.
struct FrameRenderer {
  ClipPose& pose;
  DrawDataBuilder& builder;
  const SoftwareRasterizer& rasterizer;
  DrawData& data;
  Affine worldToPixel;
  uint8_t background[4];
  RasterImage image;

  const RasterImage& render(double frame) {
    pose.evaluate(frame);
    builder.build(pose, data);
    image.rgba.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4);
    for (size_t i = 0; i < image.rgba.size(); i += 4) std::copy(background, background + 4, image.rgba.begin() + static_cast<ptrdiff_t>(i));
    rasterizer.draw(data, worldToPixel, image);
    return image;
  }
};

// Which of `count` frames fill `cells` cells: all of them when they fit, else evenly picked
// (the first and the last always among them).
std::vector<size_t> pickFrames(size_t count, size_t cells) {
  std::vector<size_t> picks;
  if (count <= cells) {
    for (size_t k = 0; k < count; ++k) picks.push_back(k);
    return picks;
  }
  for (size_t k = 0; k < cells; ++k) picks.push_back(cells == 1 ? 0 : k * (count - 1) / (cells - 1));
  return picks;
}

// The export's name as `hrt pose` reports it: the folder or file name without its extension.
std::string exportName(const std::string& input) {
  const std::filesystem::path p(input);
  return (p.has_filename() ? p : p.parent_path()).stem().string();
}

int writeContactSheet(FrameRenderer& r, Progress& progress, const std::vector<double>& frames, int32_t cols,
                      int32_t rows, const std::string& input, const std::string& clip, const std::string& output) {
  const int32_t width = r.image.width, height = r.image.height;
  const int32_t labelHeight = 3 * tools::kLabelLineHeight;
  const int32_t cellHeight = height + labelHeight;
  RasterImage sheet{cols * width, rows * cellHeight, {}};
  sheet.rgba.assign(static_cast<size_t>(sheet.width) * static_cast<size_t>(sheet.height) * 4, 0);
  const size_t cells = static_cast<size_t>(cols) * static_cast<size_t>(rows);
  const std::vector<size_t> picks = pickFrames(frames.size(), cells);
  const uint8_t labelBackground[4] = {32, 32, 32, 255}, labelText[4] = {255, 255, 255, 255};
  const std::string name = exportName(input);
  for (size_t k = 0; k < picks.size(); ++k) {
    const double frame = frames[picks[k]];
    progress.count("rendering", k + 1, picks.size());
    const RasterImage& img = r.render(frame);
    const int32_t ox = static_cast<int32_t>(k % static_cast<size_t>(cols)) * width;
    const int32_t oy = static_cast<int32_t>(k / static_cast<size_t>(cols)) * cellHeight;
    for (int32_t y = 0; y < height; ++y) {
      std::copy_n(img.rgba.begin() + static_cast<ptrdiff_t>(y) * width * 4, width * 4,
                  sheet.rgba.begin() + (static_cast<ptrdiff_t>(oy + y) * sheet.width + ox) * 4);
    }
    // The label under the cell: export, clip, frame.
    for (int32_t y = oy + height; y < oy + cellHeight; ++y) {
      for (int32_t x = ox; x < ox + width; ++x) {
        std::copy(labelBackground, labelBackground + 4, sheet.rgba.begin() + (static_cast<ptrdiff_t>(y) * sheet.width + x) * 4);
      }
    }
    const std::string lines[3] = {name, clip, "frame " + frameText(frame)};
    for (int32_t line = 0; line < 3; ++line) {
      tools::drawLabel(sheet, ox + 2, oy + height + line * tools::kLabelLineHeight, width - 4, lines[line], labelText);
    }
  }
  progress.phase("writing " + output);
  Status s = tools::writePng(sheet, output);
  progress.clear();
  if (!s) return fail(s.error().toString());
  std::string picked;
  for (size_t k = 0; k < picks.size(); ++k) picked += (k ? ", " : "") + frameText(frames[picks[k]]);
  if (picks.size() < frames.size()) {
    std::printf("%s: contact sheet of %zu of %zu frames, evenly picked (%dx%d cells of %dx%d, each labelled): %s\n",
                output.c_str(), picks.size(), frames.size(), cols, rows, width, height, picked.c_str());
  } else {
    std::printf("%s: contact sheet of %zu frames (%dx%d cells of %dx%d, each labelled): %s\n", output.c_str(),
                picks.size(), cols, rows, width, height, picked.c_str());
  }
  return kExitOk;
}

// Two passes over the frames: the first gathers their colours (one palette for all when they
// fit one), the second encodes each frame straight into the file.
int writeGif(FrameRenderer& r, Progress& progress, const std::vector<double>& frames, double fps,
             const std::string& output) {
  // GIF delays are whole centiseconds, at least 1 (some viewers slow anything under 2 down).
  const long delay = std::clamp(std::lround(100.0 / fps), 1L, 65535L);
  tools::GifColours colours;
  for (size_t k = 0; k < frames.size(); ++k) {
    progress.count("rendering (colours)", k + 1, frames.size());
    colours.add(r.render(frames[k]));
  }
  AtomicFileWriter file;
  if (Status s = file.open(output); !s) return fail(s.error().toString());
  std::string bytes;
  Result<tools::GifEncoder> encoder =
      tools::GifEncoder::begin(r.image.width, r.image.height, colours, static_cast<int>(delay), true, bytes);
  if (!encoder) return fail(output + ": " + encoder.error().message);
  for (size_t k = 0; k < frames.size(); ++k) {
    progress.count("rendering (encoding)", k + 1, frames.size());
    if (Status s = encoder->addFrame(r.render(frames[k]), bytes); !s) return fail(output + ": " + s.error().message);
    if (Status s = file.append(bytes); !s) return fail(s.error().toString());
    bytes.clear();
  }
  encoder->finish(bytes);
  if (Status s = file.append(bytes); !s) return fail(s.error().toString());
  if (Status s = file.commit(); !s) return fail(s.error().toString());
  progress.clear();
  const double shown = 100.0 / static_cast<double>(delay);
  if (std::fabs(shown - fps) > 1e-9 * fps) {
    std::printf("%s: %zu frames of %ld cs each (%g fps; asked for %g, GIF delays are whole centiseconds), %dx%d\n",
                output.c_str(), frames.size(), delay, shown, fps, r.image.width, r.image.height);
  } else {
    std::printf("%s: %zu frames at %g fps, %dx%d\n", output.c_str(), frames.size(), fps, r.image.width, r.image.height);
  }
  return kExitOk;
}

int runRender(const RenderArgs& args) {
  // The options that need no export first, so that a typo fails at once.
  Result<OutputName> output = parseOutputName(args.output);
  if (!output) return fail(output.error().message);
  if (!args.frame.empty() && !args.frames.empty()) return fail("give --frame or --frames, not both");
  uint8_t background[4];
  if (!tools::parseBackground(args.background, background)) return fail("--background expects #rrggbb or transparent");
  int32_t cols = 0, rows = 0;
  if (!args.contactSheet.empty() && !tools::parseSize(args.contactSheet, cols, rows)) {
    return fail("--contact-sheet expects COLSxROWS, e.g. 4x3");
  }
  const bool gif = output->kind == OutputName::Kind::Gif;
  if (!args.contactSheet.empty() && (gif || output->numbered)) {
    return fail("-o '" + args.output + "': a contact sheet is one .png file");
  }
  if (gif && !(args.fps >= 0 && std::isfinite(args.fps))) return fail("--fps must be a positive number");
  Bounds givenView;
  if (!args.view.empty() && !tools::parseView(args.view, givenView)) {
    return fail("--view expects x0,y0,x1,y1 with x0 < x1 and y0 < y1");
  }
  int32_t givenSize[2] = {0, 0};
  if (!args.size.empty() && !tools::parseSize(args.size, givenSize[0], givenSize[1])) {
    return fail("--size expects WxH, e.g. 512x512");
  }

  LoadOptions options;
  options.maxTextureSide = args.maxTextureSide;
  options.clips = {args.clip};   // an export's other clips are not read (an unknown name lists them)
  Progress progress;
  auto loaded = loadOrReport(args.input, options, &progress);
  if (!loaded) return kExitFailure;
  const Project& project = *loaded->project;
  const Index clip = project.findClip(args.clip);
  if (clip == kNoIndex) return fail(args.input + ": no clip named '" + args.clip + "'");
  const Clip& c = project.clips[clip];
  if (!(c.length >= 1)) {
    return fail(args.input + ": clip '" + args.clip + "' is empty (its drawings have no exposures): there is no frame to render");
  }

  std::vector<double> frames;
  const std::string list = !args.frame.empty() ? args.frame : args.frames;
  if (!list.empty()) {
    auto parsed = report::parseFrameList(list);
    if (!parsed) return fail(parsed.error().toString());
    frames = std::move(parsed.value());
    for (double f : frames) {
      // Frame f shows during [f, f + 1): the clip's frames are 1 … length, fractions included.
      if (!(f >= 1 && f < static_cast<double>(c.length) + 1)) {
        return fail(std::string(args.frame.empty() ? "--frames" : "--frame") + ": frame " + frameText(f) +
                    " is outside clip '" + args.clip + "', whose frames are 1 … " + frameText(c.length));
      }
    }
  } else {
    for (int f = 1; f <= static_cast<int>(std::floor(c.length)); ++f) frames.push_back(f);
  }
  if (args.contactSheet.empty() && !gif && !output->numbered && frames.size() > 1) {
    return fail("several frames need -o frames_%03d.png, -o out.gif or --contact-sheet");
  }

  ClipPose pose(project, clip);
  if (Status s = pose.setResolution(args.resolution); !s) return fail("--resolution: " + s.error().message);
  const std::string badSkin = tools::applySkins(project, pose, args.skins);
  if (!badSkin.empty()) return fail("--skin '" + badSkin + "': no such GROUP=SKIN in clip '" + args.clip + "'");
  DrawSettings drawSettings;
  drawSettings.step = args.step;
  DrawDataBuilder builder(pose, drawSettings);

  // Textures of the sheets this clip draws from, decoded once.
  tools::ClipTextures textures;
  if (Status decoded = tools::loadClipTextures(pose, textures); !decoded) return fail(decoded.error().toString());
  const SoftwareRasterizer& rasterizer = textures.rasterizer;

  DrawData data;
  progress.phase("framing " + args.clip);
  const tools::Framing framing = tools::frameClip(pose, builder, data, args.view.empty() ? nullptr : &givenView,
                                                  args.size.empty() ? nullptr : givenSize, &rasterizer);
  FrameRenderer renderer{pose, builder, rasterizer, data,
                         viewTransform(framing.view.x0, framing.view.y0, framing.view.x1, framing.view.y1,
                                       framing.width, framing.height),
                         {background[0], background[1], background[2], background[3]},
                         RasterImage{framing.width, framing.height, {}}};

  if (!args.contactSheet.empty()) return writeContactSheet(renderer, progress, frames, cols, rows, args.input, args.clip, args.output);
  if (gif) {
    const double fps = args.fps > 0 ? args.fps : (c.framerate > 0 ? c.framerate : 24.0);
    return writeGif(renderer, progress, frames, fps, args.output);
  }
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string path = output->forFrame(k + 1);
    Status s = tools::writePng(renderer.render(frames[k]), path);
    if (!s) return fail(s.error().toString());
    std::printf("%s: frame %g, %dx%d\n", path.c_str(), frames[k], framing.width, framing.height);
  }
  return kExitOk;
}

const RegisterCommand kRender{{50, "render", "Draw frames of a clip to PNG, GIF or a contact sheet", [](CLI::App& cmd) {
  auto args = std::make_shared<RenderArgs>();
  addExportArgument(cmd, args->input);
  addClipOption(cmd, args->clip)->required();
  cmd.add_option("--frame", args->frame, "one frame (1-based, fractional allowed)");
  cmd.add_option("--frames", args->frames, "frames and ranges a..b (default: every frame)");
  addResolutionOption(cmd, args->resolution);
  addSkinOption(cmd, args->skins);
  cmd.add_option("--size", args->size, "image size WxH (default: 512 on the longer side)");
  cmd.add_option("--view", args->view, "world rectangle x0,y0,x1,y1, y up (default: the clip's bounds)");
  cmd.add_option("--background", args->background, "#rrggbb or transparent");
  addStepOption(cmd, args->step);
  addFpsOption(cmd, args->fps);
  cmd.add_option("--contact-sheet", args->contactSheet, "COLSxROWS grid of frames in one PNG");
  cmd.add_option("-o,--output", args->output, "out.png, frames_%03d.png or out.gif")->required();
  addMaxTextureSideOption(cmd, args->maxTextureSide,
                          "draw from pages of at most N pixels a side, as an engine with that limit would");
  return std::function<int()>([args] { return runRender(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
