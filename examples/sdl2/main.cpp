// The shortest integration of hrt into an SDL2 game: load an export, play a clip in a loop, draw
// its batches with SDL_RenderGeometry. Masks (cutter / inverse cutter) are left out: SDL_Renderer
// has no second texture per draw, so masked drawings appear unmasked (see README.md).
//
//   hrt_example_sdl2 [EXPORT [CLIP]]      default: examples/demo Hop_Walk; Esc or close quits
#include <SDL.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "hrt/textures.hpp"
#include "hrt/load.hpp"
#include "hrt/render.hpp"

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "examples/demo";
  const char* clipName = argc > 2 ? argv[2] : "Hop_Walk";
  auto loaded = hrt::loadProject(path);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().toString().c_str());
    return 1;
  }
  const hrt::Project& project = *loaded->project;
  const hrt::Index clip = project.findClip(clipName);
  if (clip == hrt::kNoIndex) {
    std::fprintf(stderr, "no clip named %s\n", clipName);
    return 1;
  }

  if (SDL_Init(SDL_INIT_VIDEO) != 0) return 1;
  SDL_Window* window = SDL_CreateWindow("hrt + SDL_Renderer", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, 640, 640, 0);
  SDL_Renderer* renderer = window ? SDL_CreateRenderer(window, -1, SDL_RENDERER_PRESENTVSYNC) : nullptr;
  if (renderer == nullptr) {
    std::fprintf(stderr, "SDL: %s\n", SDL_GetError());
    return 1;
  }

  hrt::ClipPose pose(project, clip);
  hrt::DrawDataBuilder builder(pose, hrt::DrawSettings{});
  hrt::DrawData data;

  // hrt's sheets are premultiplied RGBA8: one texture each, blended (ONE, ONE_MINUS_SRC_ALPHA).
  const SDL_BlendMode premultiplied =
      SDL_ComposeCustomBlendMode(SDL_BLENDFACTOR_ONE, SDL_BLENDFACTOR_ONE_MINUS_SRC_ALPHA, SDL_BLENDOPERATION_ADD,
                                 SDL_BLENDFACTOR_ONE, SDL_BLENDFACTOR_ONE_MINUS_SRC_ALPHA, SDL_BLENDOPERATION_ADD);
  std::map<hrt::Index, SDL_Texture*> textures;
  for (hrt::Index p = 0; p < project.clips[clip].plays.count; ++p) {
    if (pose.sheetOfPlay(p) == hrt::kNoIndex) continue;
    for (const hrt::Index texture : project.texturesOf(pose.sheetOfPlay(p))) {   // the sheet and its pages
      auto pixels = hrt::loadSheetPixels(project, texture);
      if (!pixels || textures.count(texture)) continue;
      SDL_Texture* t = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STATIC,
                                         pixels->width, pixels->height);
      SDL_UpdateTexture(t, nullptr, pixels->rgba.data(), pixels->width * 4);
      SDL_SetTextureBlendMode(t, premultiplied);
      textures[texture] = t;
    }
  }

  // Frame the whole clip once: its bounds over every frame, in a square window.
  const hrt::Clip& c = project.clips[clip];
  hrt::Bounds box;
  for (double f = 1; f <= c.length; ++f) {
    pose.evaluate(f);
    builder.build(pose, data);
    box.add(hrt::boundsOf(data));
  }
  const double side = std::max(box.x1 - box.x0, box.y1 - box.y0) * 1.1;
  const double cx = (box.x0 + box.x1) / 2, cy = (box.y0 + box.y1) / 2;
  const hrt::Affine toScreen = hrt::viewTransform(cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2, 640, 640);

  std::vector<SDL_Vertex> vertices;   // reused every frame
  uint64_t colorVersion = 0, uvVersion = 0;   // the DrawData versions their colours and UVs are from
  const double fps = c.framerate > 0 ? c.framerate : 24;
  const Uint64 start = SDL_GetTicks64();
  for (bool running = true; running;) {
    for (SDL_Event e; SDL_PollEvent(&e);) {
      if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE)) running = false;
    }
    const double seconds = static_cast<double>(SDL_GetTicks64() - start) / 1000.0;
    pose.evaluate(1 + std::fmod(seconds * fps, std::max(1.0f, c.length)));   // loop the clip
    builder.build(pose, data);

    // Positions change every frame; colours and texture coordinates only with their versions.
    vertices.resize(data.vertexCount());
    if (data.colorVersion != colorVersion) {
      for (size_t i = 0; i < vertices.size(); ++i) {
        const hrt::VertexColor& rgba = data.colors[i];
        vertices[i].color = SDL_Color{rgba.r, rgba.g, rgba.b, rgba.a};   // premultiplied: tint × opacity
      }
      colorVersion = data.colorVersion;
    }
    if (data.staticVersion != uvVersion) {
      for (size_t i = 0; i < vertices.size(); ++i) vertices[i].tex_coord = SDL_FPoint{data.uvs[i].u, data.uvs[i].v};
      uvVersion = data.staticVersion;
    }
    for (size_t i = 0; i < vertices.size(); ++i) {
      const hrt::VertexPosition& p = data.positions[i];
      vertices[i].position.x = static_cast<float>(toScreen.a * p.x + toScreen.c * p.y + toScreen.tx);
      vertices[i].position.y = static_cast<float>(toScreen.b * p.x + toScreen.d * p.y + toScreen.ty);
    }
    SDL_SetRenderDrawColor(renderer, 40, 44, 52, 255);
    SDL_RenderClear(renderer);
    for (const hrt::RenderBatch& b : data.batches) {   // in order: back to front
      // uint32 indices read as int: same size and representation (they are far below 2^31).
      SDL_RenderGeometry(renderer, textures[b.sheet], vertices.data(), static_cast<int>(vertices.size()),
                         reinterpret_cast<const int*>(data.indices.data() + b.firstIndex), static_cast<int>(b.indexCount));
    }
    SDL_RenderPresent(renderer);
  }
  for (auto& [sheet, t] : textures) SDL_DestroyTexture(t);
  SDL_DestroyRenderer(renderer);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return 0;
}
