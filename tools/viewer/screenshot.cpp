// hrt-viewer --screenshot --exit: the same options, defaults and framing as `hrt render` for one
// frame, drawn by the GL backend into an offscreen target and written as a PNG.
#include "screenshot.hpp"

#include <cstdio>
#include <vector>

#include "gl_window.hpp"
#include "hrt/gl_renderer.hpp"
#include "hrt/load.hpp"
#include "png_output.hpp"
#include "render_framing.hpp"
#include "sheet_textures.hpp"

namespace hrt::viewer {

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "hrt-viewer: error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int runScreenshot(const ViewerOptions& o) {
  if (o.input.empty()) return fail("--screenshot needs an export");
  Result<LoadedProject> loaded = loadProject(o.input);
  if (!loaded) return fail(loaded.error().toString());
  const Project& project = *loaded->project;
  Index clip = o.clip.empty() ? 0 : project.findClip(o.clip);
  if (clip == kNoIndex || clip >= project.clips.size()) return fail(o.input + ": no clip named '" + o.clip + "'");
  uint8_t background[4];
  if (!tools::parseBackground(o.background, background)) return fail("--background expects #rrggbb or transparent");

  ClipPose pose(project, clip);
  if (Status s = pose.setResolution(o.resolution); !s) return fail("--resolution: " + s.error().message);
  const std::string badSkin = tools::applySkins(project, pose, o.skins);
  if (!badSkin.empty()) return fail("--skin '" + badSkin + "': no such GROUP=SKIN in the clip");
  DrawSettings settings;
  settings.step = o.step;
  settings.gpuSkinning = o.gpuSkinning;
  DrawDataBuilder builder(pose, settings);
  DrawData data;
  Bounds view;
  if (!o.view.empty() && !tools::parseView(o.view, view)) return fail("--view expects x0,y0,x1,y1 with x0 < x1 and y0 < y1");
  int32_t size[2] = {0, 0};
  if (!o.size.empty() && !tools::parseSize(o.size, size[0], size[1])) return fail("--size expects WxH, e.g. 512x512");
  // Framed as hrt render frames it: by the opaque pixels, measured with the software rasteriser.
  tools::ClipTextures cpuTextures;
  if (Status decoded = tools::loadClipTextures(pose, cpuTextures); !decoded) return fail(decoded.error().toString());
  const tools::Framing framing = tools::frameClip(pose, builder, data, o.view.empty() ? nullptr : &view,
                                                  o.size.empty() ? nullptr : size, &cpuTextures.rasterizer);

  Result<std::unique_ptr<GlWindow>> window = GlWindow::open("hrt-viewer", 64, 64, false);
  if (!window) return fail(window.error().toString());
  Result<std::unique_ptr<GlRenderer>> renderer = GlRenderer::create();
  if (!renderer) return fail(renderer.error().toString());
  Status textures = uploadClipTextures(pose, **renderer);
  if (!textures) return fail(textures.error().toString());
  GlImageTarget target;
  Status made = target.resize(framing.width, framing.height);
  if (!made) return fail(made.error().toString());

  const Bounds& v = framing.view;
  const Affine toPixels = viewTransform(v.x0, v.y0, v.x1, v.y1, framing.width, framing.height);
  // With --from, the frames before are drawn first, each built over the last, as a game does: the
  // renderer then uploads the static streams only when their version changes.
  std::vector<double> frames;
  if (o.from >= 0) {
    for (double f = o.from; f < o.frame && frames.size() < 10000; f += 1) frames.push_back(f);
  }
  frames.push_back(o.frame);
  uint64_t uploadedVersion = 0, uploadedColors = 0;
  for (double f : frames) {
    pose.evaluate(f);
    builder.build(pose, data);
    target.clear(background);
    (*renderer)->draw(data, toPixels, framing.width, framing.height, o.gpuSkinning);
    if (o.from < 0) continue;
    const size_t positions = data.positions.size() * sizeof(VertexPosition);
    const size_t masked = size_t{data.maskedVertices.end - data.maskedVertices.first} * sizeof(MatteCoord);
    const size_t colors = data.colorVersion == uploadedColors ? 0 : data.colors.size() * sizeof(VertexColor);
    std::printf("upload frame %g: %zu bytes (positions %zu, masked matte %zu, colours %zu, static %s)\n", f,
                (*renderer)->uploadedBytes(), positions, masked, colors,
                data.staticVersion == uploadedVersion ? "kept" : "changed");
    uploadedVersion = data.staticVersion;
    uploadedColors = data.colorVersion;
  }
  RasterImage image;
  target.read(image);
  Status written = tools::writePng(image, o.screenshot);
  if (!written) return fail(written.error().toString());
  std::printf("%s: frame %g, %dx%d (OpenGL)\n", o.screenshot.c_str(), o.frame, framing.width, framing.height);
  return 0;
}

}  // namespace hrt::viewer
