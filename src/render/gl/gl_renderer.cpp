// GL 3.3 core backend for DrawData (docs/rendering.md, "OpenGL backend"): one VAO over the draw
// data's streams (positions, colours, UVs, matte coordinates, indices) and per-vertex skin slots,
// one texture per sheet, and the bone matrices in a buffer texture. Positions are uploaded every
// frame, the masked vertices' matte coordinates too, colours and the static streams only when
// their versions change. Buffers only grow, so a frame allocates nothing once warm.
#include <epoxy/gl.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "hrt/gl_renderer.hpp"
#include "render/gl/gl_shaders.hpp"

namespace hrt {

namespace {

// Per vertex, what the vertex shader needs to skin it: absolute matrix indices (−1: rigid).
struct SkinVertex {
  int32_t slot[2];
  float weight[2];
  float rest[2];
};
static_assert(sizeof(SkinVertex) == 24);

Result<GLuint> compileShader(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[2048] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  return makeError(ErrorCode::Internal, "gl", 0, std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log);
}

// Grows a GL buffer to at least `bytes` (doubling; the old contents are then gone, and the
// return value says so), then writes `data` at its start. `uploaded` counts the bytes written.
bool upload(GLenum target, GLuint buffer, size_t& capacity, const void* data, size_t bytes, size_t& uploaded) {
  glBindBuffer(target, buffer);
  const bool grown = bytes > capacity;
  if (grown) {
    capacity = std::max(bytes, capacity * 2);
    glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
  uploaded += bytes;
  return grown;
}

// The software rasteriser's matte clamp: the rect's sides moved in to its border texel centres.
void centreClamp(float lo, float hi, float size, float& outLo, float& outHi) {
  if (lo > hi) std::swap(lo, hi);
  const float half = 0.5f / size;
  outLo = lo + half;
  outHi = hi - half;
  if (outLo > outHi) outLo = outHi = 0.5f * (lo + hi);
}

// The software rasteriser skips triangles whose indices are out of range; GL would read garbage.
bool indicesValid(const DrawData& data, const RenderBatch& b) {
  if (size_t{b.firstIndex} + b.indexCount > data.indices.size()) return false;
  const auto first = data.indices.begin() + b.firstIndex;
  const size_t vertices =
      std::min({data.positions.size(), data.uvs.size(), data.colors.size(), data.matteCoords.size()});
  return std::all_of(first, first + b.indexCount, [&](uint32_t i) { return i < vertices; });
}

}  // namespace

struct GlRenderer::Impl {
  GLuint program = 0, vao = 0, positionBuffer = 0, colorBuffer = 0, uvBuffer = 0, matteBuffer = 0, indexBuffer = 0,
         skinBuffer = 0;
  GLuint boneBuffer = 0, boneTexture = 0;
  size_t positionCapacity = 0, colorCapacity = 0, uvCapacity = 0, matteCapacity = 0, indexCapacity = 0,
         skinCapacity = 0, boneCapacity = 0;
  // The versions in the buffers (versions are unique across DrawData objects; 0, draw data filled
  // by hand, is uploaded every time).
  uint64_t staticVersion = 0, colorVersion = 0;
  size_t uploadedBytes = 0;   // by the last draw
  GLint uToNdcX = -1, uToNdcY = -1, uSkin = -1, uAdd = -1, uMult = -1, uHasMatte = -1, uMatteClamp = -1;
  struct Texture {
    GLuint name = 0;
    int32_t width = 0, height = 0;
  };
  std::vector<Texture> textures;   // by sheet index
  std::vector<SkinVertex> skinScratch;
  std::vector<float> boneScratch;

  ~Impl() {
    for (Texture& t : textures) glDeleteTextures(1, &t.name);
    glDeleteTextures(1, &boneTexture);
    GLuint buffers[] = {positionBuffer, colorBuffer, uvBuffer, matteBuffer, indexBuffer, skinBuffer, boneBuffer};
    glDeleteBuffers(7, buffers);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
  }

  const Texture* texture(Index sheet) const {
    return sheet < textures.size() && textures[sheet].name != 0 ? &textures[sheet] : nullptr;
  }
};

Result<std::unique_ptr<GlRenderer>> GlRenderer::create() {
  if (epoxy_gl_version() < 33) {
    return makeError(ErrorCode::Unsupported, "gl", 0, "OpenGL 3.3 is needed, the context has " + std::to_string(epoxy_gl_version() / 10) +
                                  "." + std::to_string(epoxy_gl_version() % 10));
  }
  auto impl = std::make_unique<Impl>();
  Result<GLuint> vs = compileShader(GL_VERTEX_SHADER, gl::kVertexShader);
  if (!vs) return vs.error();
  Result<GLuint> fs = compileShader(GL_FRAGMENT_SHADER, gl::kFragmentShader);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  impl->program = glCreateProgram();
  glAttachShader(impl->program, *vs);
  glAttachShader(impl->program, *fs);
  glLinkProgram(impl->program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint linked = 0;
  glGetProgramiv(impl->program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048] = {};
    glGetProgramInfoLog(impl->program, sizeof log, nullptr, log);
    return makeError(ErrorCode::Internal, "gl", 0, std::string("shader program: ") + log);
  }
  Impl& r = *impl;
  r.uToNdcX = glGetUniformLocation(r.program, "uToNdcX");
  r.uToNdcY = glGetUniformLocation(r.program, "uToNdcY");
  r.uSkin = glGetUniformLocation(r.program, "uSkin");
  r.uAdd = glGetUniformLocation(r.program, "uAdd");
  r.uMult = glGetUniformLocation(r.program, "uMult");
  r.uHasMatte = glGetUniformLocation(r.program, "uHasMatte");
  r.uMatteClamp = glGetUniformLocation(r.program, "uMatteClamp");
  glUseProgram(r.program);
  glUniform1i(glGetUniformLocation(r.program, "uTexture"), 0);
  glUniform1i(glGetUniformLocation(r.program, "uMatte"), 1);
  glUniform1i(glGetUniformLocation(r.program, "uBones"), 2);

  glGenVertexArrays(1, &r.vao);
  GLuint buffers[7];
  glGenBuffers(7, buffers);
  r.positionBuffer = buffers[0];
  r.colorBuffer = buffers[1];
  r.uvBuffer = buffers[2];
  r.matteBuffer = buffers[3];
  r.indexBuffer = buffers[4];
  r.skinBuffer = buffers[5];
  r.boneBuffer = buffers[6];
  glGenTextures(1, &r.boneTexture);

  glBindVertexArray(r.vao);
  glBindBuffer(GL_ARRAY_BUFFER, r.positionBuffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(VertexPosition), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, r.uvBuffer);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(VertexUv), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, r.colorBuffer);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(VertexColor), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, r.matteBuffer);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(MatteCoord), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, r.skinBuffer);
  constexpr auto skinStride = static_cast<GLsizei>(sizeof(SkinVertex));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 2, GL_INT, skinStride, reinterpret_cast<void*>(offsetof(SkinVertex, slot)));
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, skinStride, reinterpret_cast<void*>(offsetof(SkinVertex, weight)));
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 2, GL_FLOAT, GL_FALSE, skinStride, reinterpret_cast<void*>(offsetof(SkinVertex, rest)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.indexBuffer);
  glBindVertexArray(0);

  // A buffer texture needs storage before it is sampled: one identity matrix.
  const float identity[8] = {1, 0, 0, 1, 0, 0, 0, 0};
  upload(GL_TEXTURE_BUFFER, r.boneBuffer, r.boneCapacity, identity, sizeof identity, r.uploadedBytes);
  glBindTexture(GL_TEXTURE_BUFFER, r.boneTexture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, r.boneBuffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glUseProgram(0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) return makeError(ErrorCode::Internal, "gl", 0, "setting up the renderer failed (GL error " + std::to_string(error) + ")");
  return std::unique_ptr<GlRenderer>(new GlRenderer(std::move(impl)));
}

GlRenderer::GlRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRenderer::~GlRenderer() = default;

void GlRenderer::setTexture(Index sheet, int32_t width, int32_t height, const uint8_t* rgba) {
  if (sheet == kNoIndex) return;
  if (sheet >= impl_->textures.size()) impl_->textures.resize(sheet + 1);
  Impl::Texture& t = impl_->textures[sheet];
  if (rgba == nullptr || width <= 0 || height <= 0) {
    glDeleteTextures(1, &t.name);
    t = {};
    return;
  }
  if (t.name == 0) glGenTextures(1, &t.name);
  t.width = width;
  t.height = height;
  glBindTexture(GL_TEXTURE_2D, t.name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // Rows top to bottom, so v = 0 (the image's top) is the first row, as the UVs expect.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GlRenderer::clearTextures() {
  for (Impl::Texture& t : impl_->textures) glDeleteTextures(1, &t.name);
  impl_->textures.clear();
}

bool GlRenderer::hasTexture(Index sheet) const { return impl_->texture(sheet) != nullptr; }

size_t GlRenderer::uploadedBytes() const { return impl_->uploadedBytes; }

void GlRenderer::draw(const DrawData& data, const Affine& worldToPixel, int32_t width, int32_t height,
                      bool gpuSkinning) {
  Impl& r = *impl_;
  if (data.batches.empty() || width <= 0 || height <= 0) return;
  const bool skin = gpuSkinning && !data.skinned.empty() && !data.boneMatrices.empty();

  const size_t vertices = data.positions.size();
  r.uploadedBytes = 0;
  // A grown buffer lost its contents, so the static part is uploaded again with it.
  const bool grown = upload(GL_ARRAY_BUFFER, r.positionBuffer, r.positionCapacity, data.positions.data(),
                            vertices * sizeof(VertexPosition), r.uploadedBytes);
  if (grown || data.colorVersion == 0 || r.colorVersion != data.colorVersion) {
    upload(GL_ARRAY_BUFFER, r.colorBuffer, r.colorCapacity, data.colors.data(), data.colors.size() * sizeof(VertexColor),
           r.uploadedBytes);
    r.colorVersion = data.colorVersion;
  }
  if (grown || data.staticVersion == 0 || r.staticVersion != data.staticVersion) {
    upload(GL_ARRAY_BUFFER, r.uvBuffer, r.uvCapacity, data.uvs.data(), data.uvs.size() * sizeof(VertexUv),
           r.uploadedBytes);
    upload(GL_ARRAY_BUFFER, r.matteBuffer, r.matteCapacity, data.matteCoords.data(),
           data.matteCoords.size() * sizeof(MatteCoord), r.uploadedBytes);
    upload(GL_ELEMENT_ARRAY_BUFFER, r.indexBuffer, r.indexCapacity, data.indices.data(),
           data.indices.size() * sizeof(uint32_t), r.uploadedBytes);
    r.staticVersion = data.staticVersion;
  } else if (const VertexRange m = data.maskedVertices; !m.empty() && m.end <= data.matteCoords.size()) {
    glBindBuffer(GL_ARRAY_BUFFER, r.matteBuffer);
    const size_t bytes = (size_t{m.end} - m.first) * sizeof(MatteCoord);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(size_t{m.first} * sizeof(MatteCoord)),
                    static_cast<GLsizeiptr>(bytes), data.matteCoords.data() + m.first);
    r.uploadedBytes += bytes;
  }
  if (skin) {
    // Slots relative to each draw's matrix range become absolute; other vertices stay rigid.
    r.skinScratch.assign(vertices, SkinVertex{{-1, -1}, {0, 0}, {0, 0}});
    for (const SkinnedDraw& s : data.skinned) {
      for (uint32_t k = 0; k < s.vertexCount; ++k) {
        const size_t vi = size_t{s.firstVertex} + k, ii = size_t{s.firstInfluence} + k;
        if (vi >= r.skinScratch.size() || ii >= data.influences.size()) break;
        const VertexInfluence& in = data.influences[ii];
        SkinVertex& sv = r.skinScratch[vi];
        for (int j = 0; j < 2; ++j) {
          sv.slot[j] = static_cast<int32_t>(std::min<uint32_t>(s.firstMatrix + in.slot[j],
                                                               static_cast<uint32_t>(data.boneMatrices.size() - 1)));
          sv.weight[j] = in.weight[j];
        }
        sv.rest[0] = in.restX;
        sv.rest[1] = in.restY;
      }
    }
    upload(GL_ARRAY_BUFFER, r.skinBuffer, r.skinCapacity, r.skinScratch.data(), r.skinScratch.size() * sizeof(SkinVertex),
           r.uploadedBytes);
    r.boneScratch.resize(data.boneMatrices.size() * 8);
    for (size_t m = 0; m < data.boneMatrices.size(); ++m) {
      const Affine& a = data.boneMatrices[m];
      float* o = &r.boneScratch[m * 8];
      o[0] = static_cast<float>(a.a), o[1] = static_cast<float>(a.b), o[2] = static_cast<float>(a.c);
      o[3] = static_cast<float>(a.d), o[4] = static_cast<float>(a.tx), o[5] = static_cast<float>(a.ty);
      o[6] = o[7] = 0;
    }
    const size_t before = r.boneCapacity;
    upload(GL_TEXTURE_BUFFER, r.boneBuffer, r.boneCapacity, r.boneScratch.data(), r.boneScratch.size() * sizeof(float),
           r.uploadedBytes);
    if (r.boneCapacity != before) {   // new storage: attach it to the buffer texture again
      glBindTexture(GL_TEXTURE_BUFFER, r.boneTexture);
      glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, r.boneBuffer);
    }
  } else if (r.skinCapacity == 0) {
    // The skin attributes are read even when unused: give them storage once.
    const SkinVertex rigid{{-1, -1}, {0, 0}, {0, 0}};
    upload(GL_ARRAY_BUFFER, r.skinBuffer, r.skinCapacity, &rigid, sizeof rigid, r.uploadedBytes);
  }

  // world → pixel (y down) → NDC: x_ndc = 2·px/W − 1, y_ndc = 1 − 2·py/H.
  const double sx = 2.0 / width, sy = -2.0 / height;
  const Affine& m = worldToPixel;
  const float toX[3] = {static_cast<float>(sx * m.a), static_cast<float>(sx * m.c), static_cast<float>(sx * m.tx - 1)};
  const float toY[3] = {static_cast<float>(sy * m.b), static_cast<float>(sy * m.d), static_cast<float>(sy * m.ty + 1)};

  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);   // mirrored sprites and folded mesh cells arrive with the other winding
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DITHER);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(r.program);
  glUniform3fv(r.uToNdcX, 1, toX);
  glUniform3fv(r.uToNdcY, 1, toY);
  glUniform1i(r.uSkin, skin ? 1 : 0);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_BUFFER, r.boneTexture);
  glBindVertexArray(r.vao);

  for (const RenderBatch& b : data.batches) {
    const Impl::Texture* tex = r.texture(b.sheet);
    if (tex == nullptr || b.indexCount == 0) continue;
    if (!indicesValid(data, b)) continue;   // GL does not promise to survive out-of-range indices
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex->name);
    float add = 1, mult = 0;
    if (b.mask == MaskMode::Cutter) add = 1, mult = -1;
    if (b.mask == MaskMode::InverseCutter) add = 0, mult = 1;
    const Impl::Texture* matte = b.mask == MaskMode::None ? nullptr : r.texture(b.matteSheet);
    float clampRect[4] = {0, 0, 1, 1};
    if (matte != nullptr) {
      centreClamp(b.matteRect[0], b.matteRect[2], static_cast<float>(matte->width), clampRect[0], clampRect[2]);
      centreClamp(b.matteRect[1], b.matteRect[3], static_cast<float>(matte->height), clampRect[1], clampRect[3]);
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, matte->name);
    }
    glUniform1f(r.uAdd, add);
    glUniform1f(r.uMult, mult);
    glUniform1i(r.uHasMatte, matte != nullptr ? 1 : 0);
    glUniform4fv(r.uMatteClamp, 1, clampRect);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(b.indexCount), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(size_t{b.firstIndex} * sizeof(uint32_t)));
  }
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  glUseProgram(0);
}

}  // namespace hrt
