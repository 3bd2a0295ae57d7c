#include "engine/render/internal/gl_renderer.h"

#include <algorithm>
#include <cstring>

#include "engine/core/config_error.h"

namespace slip::internal {
namespace {

constexpr float kFloorHalfSize = 20.0f;  // [m]
constexpr float kShadowLift = 0.0005f;   // shadows float this far above the floor [m]

const char* kLitVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal;
uniform mat4 u_view_proj;
out vec3 v_pos;
out vec3 v_normal;
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  v_pos = p.xyz;
  v_normal = u_normal * a_normal;
  gl_Position = u_view_proj * p;
})";

// key light + light from the eye + hemisphere ambient + a little specular; two-sided
const char* kLitFs = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
uniform vec4 u_colour;
uniform vec3 u_light;
uniform vec3 u_eye;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_pos);
  vec3 l = normalize(-u_light);
  float key = max(dot(n, l), 0.0);
  float fill = max(dot(n, v), 0.0);
  float hemi = 0.5 + 0.5 * n.z;
  float spec = pow(max(dot(n, normalize(l + v)), 0.0), 40.0);
  vec3 c = u_colour.rgb * (0.18 + 0.17 * hemi + 0.55 * key + 0.22 * fill) + vec3(0.18 * spec);
  frag = vec4(min(c, vec3(1.0)), u_colour.a);
})";

// planar shadow: every vertex pushed along the light onto the floor
const char* kShadowVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform vec3 u_light;
uniform float u_floor;
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  float h = max(p.z - u_floor, 0.0);
  vec3 q = p.xyz - u_light * (h / min(u_light.z, -1e-3));
  q.z = u_floor;
  gl_Position = u_view_proj * vec4(q, 1.0);
})";

const char* kShadowFs = R"(#version 330 core
out vec4 frag;
void main() { frag = vec4(0.0, 0.0, 0.0, 0.35); })";

const char* kFloorVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
uniform float u_floor;
out vec3 v_pos;
void main() {
  v_pos = vec3(a_pos.xy, u_floor);
  gl_Position = u_view_proj * vec4(v_pos, 1.0);
})";

// checker that fades into the background with distance (no aliasing far away)
const char* kFloorFs = R"(#version 330 core
in vec3 v_pos;
uniform vec3 u_eye;
uniform float u_cell;
uniform vec3 u_bottom;
out vec4 frag;
void main() {
  vec2 c = floor(v_pos.xy / u_cell);
  float checker = mod(c.x + c.y, 2.0);
  vec3 base = mix(vec3(0.46, 0.47, 0.49), vec3(0.56, 0.57, 0.59), checker);
  float d = length(u_eye - v_pos);
  float fade = clamp((d - 2.0) / 10.0, 0.0, 1.0);
  frag = vec4(mix(base, u_bottom, fade), 1.0);
})";

// full-screen triangle on the far plane with a vertical gradient (drawn last: the depth test
// rejects every pixel something else covers before its fragment runs)
const char* kBackgroundVs = R"(#version 330 core
out float v_t;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_t = p.y * 0.5;
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
})";

const char* kBackgroundFs = R"(#version 330 core
in float v_t;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag;
void main() { frag = vec4(mix(u_bottom, u_top, clamp(v_t, 0.0, 1.0)), 1.0); })";

[[noreturn]] void Fail(const std::string& what, const std::string& detail) {
  ThrowConfigError({"OpenGL", 0, "", ""}, what + ": " + detail, "the renderer needs OpenGL 3.3 core");
}

GLuint Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    Fail("shader does not compile", log);
  }
  return s;
}

GLuint Link(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  const GLuint v = Compile(GL_VERTEX_SHADER, vs), f = Compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p, sizeof(log), nullptr, log);
    Fail("program does not link", log);
  }
  return p;
}

template <typename Program>
Program MakeProgram(const char* vs, const char* fs) {
  Program p;
  p.id = Link(vs, fs);
  p.model = glGetUniformLocation(p.id, "u_model");
  p.normal = glGetUniformLocation(p.id, "u_normal");
  p.view_proj = glGetUniformLocation(p.id, "u_view_proj");
  p.colour = glGetUniformLocation(p.id, "u_colour");
  p.light = glGetUniformLocation(p.id, "u_light");
  p.eye = glGetUniformLocation(p.id, "u_eye");
  p.floor = glGetUniformLocation(p.id, "u_floor");
  p.cell = glGetUniformLocation(p.id, "u_cell");
  p.top = glGetUniformLocation(p.id, "u_top");
  p.bottom = glGetUniformLocation(p.id, "u_bottom");
  return p;
}

Eigen::Matrix4f ModelMatrix(const DrawItem& item) {
  Eigen::Matrix4d M = item.X_WM.matrix();
  M.block<3, 3>(0, 0) = M.block<3, 3>(0, 0) * item.scale.asDiagonal();
  return M.cast<float>();
}

}  // namespace

GlRenderer::GlRenderer(bool offscreen, int samples, const std::string& context)
    : offscreen_(offscreen), samples_(std::max(0, samples)) {
  if (epoxy_gl_version() < 33 || epoxy_is_desktop_gl() == 0)
    Fail("context too old", "got version " + std::to_string(epoxy_gl_version()));
  describe_ = std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + ", " +
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + (context.empty() ? "" : ", " + context);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples_ > 1) samples_ = std::min(samples_, static_cast<int>(max_samples));
  lit_ = MakeProgram<Program>(kLitVs, kLitFs);
  shadow_ = MakeProgram<Program>(kShadowVs, kShadowFs);
  floor_ = MakeProgram<Program>(kFloorVs, kFloorFs);
  background_ = MakeProgram<Program>(kBackgroundVs, kBackgroundFs);
  glGenVertexArrays(1, &empty_vao_);

  // the floor: two triangles, z from the uniform
  const float s = kFloorHalfSize;
  const float quad[] = {-s, -s, 0, s, -s, 0, s, s, 0, -s, -s, 0, s, s, 0, -s, s, 0};
  glGenVertexArrays(1, &floor_vao_);
  glBindVertexArray(floor_vao_);
  glGenBuffers(1, &floor_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, floor_vbo_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
}

GlRenderer::~GlRenderer() {
  // the context is still current here (owners destroy the renderer before the context)
  for (Mesh& m : meshes_) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(2, m.vbo);
    glDeleteBuffers(1, &m.ebo);
  }
  for (const Program* p : {&lit_, &shadow_, &floor_, &background_}) glDeleteProgram(p->id);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteVertexArrays(1, &floor_vao_);
  glDeleteBuffers(1, &floor_vbo_);
  DeleteTargets();
}

int GlRenderer::AddMesh(const RenderMesh& mesh) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(2, m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.positions.size() * sizeof(float)), mesh.positions.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[1]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.normals.size() * sizeof(float)), mesh.normals.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &m.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(mesh.indices.size());
  meshes_.push_back(m);
  return static_cast<int>(meshes_.size()) - 1;
}

void GlRenderer::DeleteTargets() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(1, &colour_rb_);
  glDeleteRenderbuffers(1, &depth_rb_);
  glDeleteRenderbuffers(1, &resolve_rb_);
  fbo_ = resolve_fbo_ = colour_rb_ = depth_rb_ = resolve_rb_ = 0;
  target_w_ = target_h_ = 0;
}

void GlRenderer::ResizeTargets(int width, int height) {
  // scene: MSAA renderbuffers resolved into a plain one, or (offscreen, no antialiasing) a plain
  // renderbuffer read directly; a window without MSAA is drawn into directly
  if (width == target_w_ && height == target_h_) return;
  DeleteTargets();
  const bool msaa = samples_ > 1;
  if (!offscreen_ && !msaa) return;
  auto storage = [&](GLuint rb, GLenum format, int samples) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &colour_rb_);
  storage(colour_rb_, GL_RGBA8, samples_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  glGenRenderbuffers(1, &depth_rb_);
  storage(depth_rb_, GL_DEPTH24_STENCIL8, samples_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) Fail("framebuffer", "incomplete");
  if (msaa) {
    glGenFramebuffers(1, &resolve_fbo_);
    glGenRenderbuffers(1, &resolve_rb_);
    storage(resolve_rb_, GL_RGBA8, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) Fail("resolve framebuffer", "incomplete");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  target_w_ = width;
  target_h_ = height;
}

void GlRenderer::Present() {
  // scene target -> output: resolve the samples (a window gets the resolved frame)
  const int w = target_w_, h = target_h_;
  if (fbo_ == 0) return;  // drawn straight into the window
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (!offscreen_) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlRenderer::DrawMeshes(const Program& p, const std::vector<DrawItem>& items, bool blended_pass) {
  for (const DrawItem& item : items) {
    if (item.mesh < 0 || item.mesh >= static_cast<int>(meshes_.size())) continue;
    if ((item.rgba.w() < 1.0f) != blended_pass) continue;
    const Eigen::Matrix4f M = ModelMatrix(item);
    glUniformMatrix4fv(p.model, 1, GL_FALSE, M.data());
    if (p.normal >= 0) {
      const Eigen::Matrix3f N = M.block<3, 3>(0, 0).inverse().transpose();
      glUniformMatrix3fv(p.normal, 1, GL_FALSE, N.data());
    }
    if (p.colour >= 0) glUniform4fv(p.colour, 1, item.rgba.data());
    const Mesh& m = meshes_[item.mesh];
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  }
}

void GlRenderer::Draw(const RenderView& view, const std::vector<DrawItem>& items) {
  ResizeTargets(view.width, view.height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, view.width, view.height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glStencilMask(0xff);
  glClearStencil(0);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  const Eigen::Matrix4f VP = view.projection * view.view;
  const Eigen::Vector3f light = view.light_dir.normalized();

  // opaque items first (the floor and background behind them are rejected by depth)
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glUseProgram(lit_.id);
  glUniformMatrix4fv(lit_.view_proj, 1, GL_FALSE, VP.data());
  glUniform3fv(lit_.light, 1, light.data());
  glUniform3fv(lit_.eye, 1, view.eye.data());
  DrawMeshes(lit_, items, false);
  // floor, then each point of it darkened at most once by the shadows (stencil)
  if (view.floor) {
    glUseProgram(floor_.id);
    glUniformMatrix4fv(floor_.view_proj, 1, GL_FALSE, VP.data());
    glUniform1f(floor_.floor, view.floor_height);
    glUniform1f(floor_.cell, view.floor_cell);
    glUniform3fv(floor_.eye, 1, view.eye.data());
    glUniform3fv(floor_.bottom, 1, view.background_bottom.data());
    glBindVertexArray(floor_vao_);
    glDrawArrays(GL_TRIANGLES, 0, 6);

    glUseProgram(shadow_.id);
    glUniformMatrix4fv(shadow_.view_proj, 1, GL_FALSE, VP.data());
    glUniform3fv(shadow_.light, 1, light.data());
    glUniform1f(shadow_.floor, view.floor_height + kShadowLift);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDepthMask(GL_FALSE);
    DrawMeshes(shadow_, items, false);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
  }

  // the background where nothing was drawn (far plane, depth test)
  glDepthMask(GL_FALSE);
  glUseProgram(background_.id);
  glUniform3fv(background_.top, 1, view.background_top.data());
  glUniform3fv(background_.bottom, 1, view.background_bottom.data());
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);

  // blended items without depth writes
  glUseProgram(lit_.id);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  DrawMeshes(lit_, items, true);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  Present();
  glBindVertexArray(0);
  glUseProgram(0);
}

void GlRenderer::ReadPixels(Image& out) {
  // from the output (offscreen) or the window's back buffer; rows bottom-up, flipped to top-first
  GLint viewport[4] = {0, 0, target_w_, target_h_};
  if (!offscreen_) {
    glGetIntegerv(GL_VIEWPORT, viewport);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_ ? resolve_fbo_ : fbo_);
  }
  const int width = viewport[2], height = viewport[3];
  if (out.width != width || out.height != height) out = Image(width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    uint8_t* a = out.rgba.data() + y * row;
    uint8_t* b = out.rgba.data() + (height - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace slip::internal
