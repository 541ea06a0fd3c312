// hrt render: frames of a clip drawn by the software rasteriser, to PNG files, a GIF or a contact
// sheet.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "commands.hpp"
#include "hrt/convert.hpp"
#include "hrt/render.hpp"
#include "io/atomic_write.hpp"
#include "io/gif.hpp"
#include "load_or_report.hpp"
#include "png_output.hpp"
#include "render_framing.hpp"
#include "report/pose_report.hpp"

namespace hrt::cli {

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "hrt: error: %s\n", message.c_str());
  return kExitFailure;
}

std::string formatPattern(const std::string& pattern, int n) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), n);
  return buf;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int runRender(const RenderArgs& args) {
  LoadOptions options;
  options.maxTextureSide = args.maxTextureSide;
  auto loaded = loadOrReport(args.input, options);
  if (!loaded) return kExitFailure;
  const Project& project = *loaded->project;
  const Index clip = project.findClip(args.clip);
  if (clip == kNoIndex) return fail(args.input + ": no clip named '" + args.clip + "'");
  const Clip& c = project.clips[clip];

  std::vector<double> frames;
  if (!args.frame.empty() && !args.frames.empty()) return fail("give --frame or --frames, not both");
  const std::string list = !args.frame.empty() ? args.frame : args.frames;
  if (!list.empty()) {
    auto parsed = report::parseFrameList(list);
    if (!parsed) return fail(parsed.error().toString());
    frames = std::move(parsed.value());
  } else {
    for (int f = 1; f <= static_cast<int>(std::floor(c.length)); ++f) frames.push_back(f);
    if (frames.empty()) frames.push_back(1);
  }
  uint8_t background[4];
  if (!tools::parseBackground(args.background, background)) return fail("--background expects #rrggbb or transparent");
  int32_t cols = 0, rows = 0;
  if (!args.contactSheet.empty() && !tools::parseSize(args.contactSheet, cols, rows)) {
    return fail("--contact-sheet expects COLSxROWS, e.g. 4x3");
  }
  const bool gif = endsWith(args.output, ".gif");
  const bool pattern = args.output.find('%') != std::string::npos;
  if (args.contactSheet.empty() && !gif && !pattern && frames.size() > 1) {
    return fail("several frames need -o frames_%03d.png, -o out.gif or --contact-sheet");
  }

  ClipPose pose(project, clip);
  pose.setResolution(args.resolution);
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
  Bounds givenView;
  if (!args.view.empty() && !tools::parseView(args.view, givenView)) {
    return fail("--view expects x0,y0,x1,y1 with x0 < x1 and y0 < y1");
  }
  int32_t givenSize[2] = {0, 0};
  if (!args.size.empty() && !tools::parseSize(args.size, givenSize[0], givenSize[1])) {
    return fail("--size expects WxH, e.g. 512x512");
  }
  const tools::Framing framing = tools::frameClip(pose, builder, data, args.view.empty() ? nullptr : &givenView,
                                                  args.size.empty() ? nullptr : givenSize, &rasterizer);
  const Bounds& view = framing.view;
  const int32_t width = framing.width, height = framing.height;
  const Affine worldToPixel = viewTransform(view.x0, view.y0, view.x1, view.y1, width, height);

  std::vector<RasterImage> images;
  for (double f : frames) {
    pose.evaluate(f);
    builder.build(pose, data);
    RasterImage image{width, height, {}};
    image.rgba.resize(static_cast<size_t>(width) * height * 4);
    for (size_t i = 0; i < image.rgba.size(); i += 4) std::copy(background, background + 4, image.rgba.begin() + i);
    rasterizer.draw(data, worldToPixel, image);
    images.push_back(std::move(image));
  }

  if (!args.contactSheet.empty()) {
    // A grid of frames, evenly picked from the list when it holds more than the grid.
    RasterImage sheet{cols * width, rows * height, {}};
    sheet.rgba.assign(static_cast<size_t>(sheet.width) * sheet.height * 4, 0);
    const size_t cells = static_cast<size_t>(cols) * rows;
    for (size_t k = 0; k < cells && k < images.size(); ++k) {
      const size_t pick = images.size() <= cells ? k : k * (images.size() - 1) / (cells - 1 ? cells - 1 : 1);
      const RasterImage& img = images[pick];
      const int32_t ox = static_cast<int32_t>(k % cols) * width, oy = static_cast<int32_t>(k / cols) * height;
      for (int32_t y = 0; y < height; ++y) {
        std::copy_n(img.rgba.begin() + static_cast<ptrdiff_t>(y) * width * 4, width * 4,
                    sheet.rgba.begin() + (static_cast<ptrdiff_t>(oy + y) * sheet.width + ox) * 4);
      }
    }
    Status s = tools::writePng(sheet, args.output);
    if (!s) return fail(s.error().toString());
    std::printf("%s: contact sheet of %zu frames (%dx%d cells of %dx%d)\n", args.output.c_str(),
                std::min(cells, images.size()), cols, rows, width, height);
    return kExitOk;
  }
  if (gif) {
    const double fps = args.fps > 0 ? args.fps : (c.framerate > 0 ? c.framerate : 24.0);
    std::vector<io::Image> gifFrames;
    for (const RasterImage& img : images) gifFrames.push_back(io::Image{img.width, img.height, img.rgba});
    Result<std::string> bytes = io::encodeGif(gifFrames, static_cast<int>(std::lround(100.0 / fps)), true);
    if (!bytes) return fail(bytes.error().toString());
    Status s = io::writeFileAtomically(args.output, *bytes);
    if (!s) return fail(s.error().toString());
    std::printf("%s: %zu frames at %g fps, %dx%d\n", args.output.c_str(), images.size(), fps, width, height);
    return kExitOk;
  }
  for (size_t k = 0; k < images.size(); ++k) {
    const std::string path = pattern ? formatPattern(args.output, static_cast<int>(k + 1)) : args.output;
    Status s = tools::writePng(images[k], path);
    if (!s) return fail(s.error().toString());
    std::printf("%s: frame %g, %dx%d\n", path.c_str(), frames[k], width, height);
  }
  return kExitOk;
}

}  // namespace hrt::cli
