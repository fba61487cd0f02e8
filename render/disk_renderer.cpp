#include "render/disk_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "render/gl_program.hpp"

namespace crater::render {

namespace {

// Disks: a quad per instance, corners in [-1, 1]², grown by one pixel beyond
// the radius so the antialiased edge fits. Everything arrives in pixels.
constexpr const char* kDiskVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec3 a_disk;    // centre x, y, radius [px]
layout(location = 2) in vec4 a_colour;
uniform vec2 u_viewport;                // [px]
out vec2 v_local;                       // offset from the centre [px]
flat out float v_radius;
flat out vec4 v_colour;
void main() {
  v_local = a_corner * (a_disk.z + 1.0);
  v_radius = a_disk.z;
  v_colour = a_colour;
  gl_Position = vec4((a_disk.xy + v_local) / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
)";

// Coverage falls from 1 to 0 over the pixel centred on the edge; an optional
// outline ring of u_outline_px inside it.
constexpr const char* kDiskFragment = R"(#version 330 core
in vec2 v_local;
flat in float v_radius;
flat in vec4 v_colour;
uniform float u_outline_px;
uniform vec4 u_outline_colour;
out vec4 frag;
void main() {
  float d = length(v_local);
  float coverage = clamp(v_radius - d + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  vec3 rgb = v_colour.rgb;
  if (u_outline_px > 0.0) {
    float fill = clamp(v_radius - u_outline_px - d + 0.5, 0.0, 1.0);
    rgb = mix(u_outline_colour.rgb, rgb, fill);
  }
  frag = vec4(rgb, v_colour.a * coverage);
}
)";

// Force lines: a quad per instance along the segment, corners x in {0, 1}
// (along), y in {-1, 1} (across); antialiased across. Lines thinner than a
// pixel are drawn one pixel wide with proportionally less opacity.
constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 a_ends;    // p0.xy, p1.xy [px]
layout(location = 2) in float a_width;  // [px]
layout(location = 3) in vec4 a_colour;
uniform vec2 u_viewport;
out float v_across;
flat out float v_half_width;
flat out vec4 v_colour;
void main() {
  vec2 d = a_ends.zw - a_ends.xy;
  float len = length(d);
  vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  float w = max(a_width, 1.0);
  v_half_width = 0.5 * w;
  v_across = a_corner.y * (0.5 * w + 1.0);
  v_colour = vec4(a_colour.rgb, a_colour.a * a_width / w);
  vec2 p = mix(a_ends.xy, a_ends.zw, a_corner.x) + normal * v_across;
  gl_Position = vec4(p / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in float v_across;
flat in float v_half_width;
flat in vec4 v_colour;
out vec4 frag;
void main() {
  float coverage = clamp(v_half_width - abs(v_across) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  frag = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

struct DiskInstance {
  float x, y, r;
  std::uint8_t rgba[4];
};
static_assert(sizeof(DiskInstance) == 16);

struct LineInstance {
  float x0, y0, x1, y1, width;
  std::uint8_t rgba[4];
};
static_assert(sizeof(LineInstance) == 24);

const void* offset(std::size_t bytes) { return reinterpret_cast<const void*>(bytes); }

void check_gl(const char* where) {
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
    throw RenderError(std::string("disk renderer: OpenGL error 0x") + [err] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%04x", static_cast<unsigned>(err));
      return std::string(hex);
    }() + " " + where);
}

// Integer range of periodic shifts k for which [lo + k·period, hi + k·period]
// meets [view_lo, view_hi] (empty when k_max < k_min).
struct Shifts {
  long k_min, k_max;
};
Shifts shifts(double lo, double hi, double view_lo, double view_hi, double period) {
  if (!(period > 0.0)) {
    const bool meets = hi >= view_lo && lo <= view_hi;
    return {0, meets ? 0 : -1};
  }
  const double a = std::ceil((view_lo - hi) / period);
  const double b = std::floor((view_hi - lo) / period);
  // A view many periods wide would not be useful; cap the work.
  if (!(a <= b)) return {0, -1};
  const double cap = 64.0;
  return {static_cast<long>(a), static_cast<long>(std::min(b, a + cap))};
}

void put_colour(std::uint8_t (&dst)[4], Rgba c) {
  dst[0] = c.r;
  dst[1] = c.g;
  dst[2] = c.b;
  dst[3] = c.a;
}

}  // namespace

struct DiskRenderer::Gl {
  GLuint disk_program = 0, line_program = 0;
  GLint disk_viewport = -1, disk_outline_px = -1, disk_outline_colour = -1, line_viewport = -1;
  GLuint disk_vao = 0, line_vao = 0;
  GLuint disk_corners = 0, line_corners = 0;
  GLuint disk_instances = 0, line_instances = 0;
  std::size_t disk_capacity = 0, line_capacity = 0;  // bytes
  std::vector<DiskInstance> disks;
  std::vector<LineInstance> lines;
  std::vector<Contact> contacts;
};

namespace {
// Uploads `bytes` into `buffer`, growing its store geometrically (orphaning
// keeps llvmpipe from waiting on the previous frame).
void upload(GLuint buffer, const void* data, std::size_t bytes, std::size_t& capacity) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (bytes > capacity) capacity = std::max<std::size_t>(bytes + bytes / 2, 4096);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}
}  // namespace

Camera frame_world(const sim::World& world, int width, int height, double margin) {
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  double xl = std::numeric_limits<double>::infinity(), xh = -xl, yl = xl, yh = -xl;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sim::Kind::Projectile) continue;
    xl = std::min(xl, p.x[i] - p.radius[i]);
    xh = std::max(xh, p.x[i] + p.radius[i]);
    yl = std::min(yl, p.y[i] - p.radius[i]);
    yh = std::max(yh, p.y[i] + p.radius[i]);
  }
  if (box.periodic_x || !(xl <= xh)) {
    xl = box.x_min;
    xh = box.x_min + box.width;
  }
  if (!(yl <= yh)) {
    yl = 0.0;
    yh = 0.0;
  }
  margin = std::max(0.0, margin);
  double w = (xh - xl) + 2.0 * margin, h = (yh - yl) + 2.0 * margin;
  const double aspect = height > 0 && width > 0 ? static_cast<double>(width) / height : 1.0;
  if (!(w > 0.0)) w = 1.0;
  if (w < h * aspect)
    w = h * aspect;
  else
    h = w / aspect;
  const double cx = 0.5 * (xl + xh), cy = 0.5 * (yl + yh);
  return {cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
}

Camera frame_region(double cx, double cy, double w, int width, int height) {
  const double aspect = height > 0 && width > 0 ? static_cast<double>(width) / height : 1.0;
  const double h = w / aspect;
  return {cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
}

Viewport fit(const Camera& camera, int width, int height) {
  const double cw = camera.x1 - camera.x0, ch = camera.y1 - camera.y0;
  if (!(cw > 0.0) || !(ch > 0.0) || !std::isfinite(cw) || !std::isfinite(ch))
    throw RenderError("camera: empty or invalid rectangle (" + std::to_string(camera.x0) + ", " +
                      std::to_string(camera.y0) + ") - (" + std::to_string(camera.x1) + ", " +
                      std::to_string(camera.y1) + ")");
  if (width <= 0 || height <= 0)
    throw RenderError("camera: image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is not positive");
  Viewport v;
  v.width = width;
  v.height = height;
  v.scale = std::min(width / cw, height / ch);
  v.origin_x = 0.5 * (camera.x0 + camera.x1) - 0.5 * width / v.scale;
  v.origin_y = 0.5 * (camera.y0 + camera.y1) - 0.5 * height / v.scale;
  return v;
}

DiskRenderer::DiskRenderer(OffscreenContext& context) : context_(context), gl_(new Gl) {
  context_.make_current();
  Gl& g = *gl_;
  try {
    g.disk_program = link_program(kDiskVertex, kDiskFragment, "disk renderer: the disk program");
    g.line_program = link_program(kLineVertex, kLineFragment, "disk renderer: the force line program");
  } catch (...) {
    if (g.disk_program) glDeleteProgram(g.disk_program);
    delete gl_;
    throw;
  }
  g.disk_viewport = glGetUniformLocation(g.disk_program, "u_viewport");
  g.disk_outline_px = glGetUniformLocation(g.disk_program, "u_outline_px");
  g.disk_outline_colour = glGetUniformLocation(g.disk_program, "u_outline_colour");
  g.line_viewport = glGetUniformLocation(g.line_program, "u_viewport");

  const float disk_quad[] = {-1.f, -1.f, 1.f, -1.f, -1.f, 1.f, 1.f, 1.f};
  const float line_quad[] = {0.f, -1.f, 1.f, -1.f, 0.f, 1.f, 1.f, 1.f};
  glGenVertexArrays(1, &g.disk_vao);
  glGenVertexArrays(1, &g.line_vao);
  GLuint buffers[4];
  glGenBuffers(4, buffers);
  g.disk_corners = buffers[0];
  g.disk_instances = buffers[1];
  g.line_corners = buffers[2];
  g.line_instances = buffers[3];

  glBindVertexArray(g.disk_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.disk_corners);
  glBufferData(GL_ARRAY_BUFFER, sizeof disk_quad, disk_quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, offset(0));
  upload(g.disk_instances, nullptr, 0, g.disk_capacity);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(DiskInstance), offset(0));
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(DiskInstance),
                        offset(offsetof(DiskInstance, rgba)));
  glVertexAttribDivisor(2, 1);

  glBindVertexArray(g.line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.line_corners);
  glBufferData(GL_ARRAY_BUFFER, sizeof line_quad, line_quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, offset(0));
  upload(g.line_instances, nullptr, 0, g.line_capacity);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineInstance), offset(0));
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(LineInstance),
                        offset(offsetof(LineInstance, width)));
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(LineInstance),
                        offset(offsetof(LineInstance, rgba)));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("while setting up the disk renderer");
}

DiskRenderer::~DiskRenderer() {
  try {
    context_.make_current();
    const GLuint buffers[] = {gl_->disk_corners, gl_->disk_instances, gl_->line_corners,
                              gl_->line_instances};
    glDeleteBuffers(4, buffers);
    glDeleteVertexArrays(1, &gl_->disk_vao);
    glDeleteVertexArrays(1, &gl_->line_vao);
    glDeleteProgram(gl_->disk_program);
    glDeleteProgram(gl_->line_program);
  } catch (...) {
    // The context is going away anyway; its objects go with it.
  }
  delete gl_;
}

Image DiskRenderer::render(const sim::World& world, const Camera& camera, const RenderOptions& options) {
  draw(world, camera, options);
  return context_.read_back(options.width, options.height);
}

void DiskRenderer::draw(const sim::World& world, const Camera& camera, const RenderOptions& options) {
  if (options.width > context_.width() || options.height > context_.height())
    throw RenderError("render: a " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " frame does not fit the " +
                      std::to_string(context_.width()) + "x" + std::to_string(context_.height()) +
                      " offscreen context");
  const Viewport vp = fit(camera, options.width, options.height);
  context_.make_current();
  Gl& g = *gl_;
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  const double period = box.periodic_x && box.width > 0.0 ? box.width : 0.0;
  const double s = vp.scale;

  // Visible world range, limited to one period centred on the view.
  double view_x0 = vp.origin_x, view_x1 = vp.origin_x + options.width / s;
  const double view_y0 = vp.origin_y, view_y1 = vp.origin_y + options.height / s;
  int clip_x0 = 0, clip_x1 = options.width;
  if (period > 0.0 && options.one_period && view_x1 - view_x0 > period) {
    const double centre = 0.5 * (view_x0 + view_x1);
    view_x0 = centre - 0.5 * period;
    view_x1 = centre + 0.5 * period;
    clip_x0 = std::clamp(static_cast<int>(std::lround((view_x0 - vp.origin_x) * s)), 0, options.width);
    clip_x1 = std::clamp(static_cast<int>(std::lround((view_x1 - vp.origin_x) * s)), 0, options.width);
  }

  // Colours.
  const ColourContext cc = make_colour_context(world, options.mode, options.band_width, options.speed_max,
                                                 options.overlap_max);
  info_ = FrameInfo{};
  info_.viewport = vp;
  info_.range = colour_range(cc);
  const bool chains = options.force_chains || options.mode == ColourMode::Force;

  // Disk instances: projectiles last, so the ball is drawn over anything it overlaps.
  g.disks.clear();
  g.disks.reserve(p.size() + p.size() / 16);
  const double pad = 1.5 / s;  // the antialiased rim reaches half a pixel beyond the radius
  const auto add_disk = [&](std::size_t i) {
    const double r = p.radius[i];
    if (p.y[i] + r + pad < view_y0 || p.y[i] - r - pad > view_y1) return;
    const Shifts k = shifts(p.x[i] - r - pad, p.x[i] + r + pad, view_x0, view_x1, period);
    if (k.k_max < k.k_min) return;
    DiskInstance d{};
    d.y = static_cast<float>((p.y[i] - vp.origin_y) * s);
    d.r = static_cast<float>(r * s);
    put_colour(d.rgba, colour_of(p, i, cc));
    for (long n = k.k_min; n <= k.k_max; ++n) {
      d.x = static_cast<float>((p.x[i] + static_cast<double>(n) * period - vp.origin_x) * s);
      g.disks.push_back(d);
    }
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != sim::Kind::Projectile) add_disk(i);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Projectile) add_disk(i);

  // Force lines between the centres of touching pairs.
  g.lines.clear();
  if (chains) {
    contact_forces(world, g.contacts);
    const double fmax = options.force_max > 0.0 ? options.force_max : robust_force_max(p, g.contacts);
    info_.force_max = fmax;
    if (options.mode == ColourMode::Force) info_.range = {0.0, fmax};
    g.lines.reserve(g.contacts.size());
    for (const Contact& c : g.contacts) {
      double xa = p.x[c.i], ya = p.y[c.i], xb = xa + c.dx, yb = ya + c.dy;
      // A line across a much larger disk (the ball) would cross all of it:
      // there it ends at the contact instead.
      const double ri = p.radius[c.i], rj = p.radius[c.j];
      if (ri > 2.0 * rj || rj > 2.0 * ri) {
        const double d = std::hypot(c.dx, c.dy);
        if (d > 0.0) {
          const double overlap = ri + rj - d;
          if (ri > rj) {  // move a towards b: the contact, mid-overlap
            const double u = (ri - 0.5 * overlap) / d;
            xa += u * c.dx;
            ya += u * c.dy;
          } else {
            const double u = (rj - 0.5 * overlap) / d;
            xb -= u * c.dx;
            yb -= u * c.dy;
          }
        }
      }
      const double t = std::clamp(c.fn / fmax, 0.0, 1.0);
      const double width_px =
          options.chain_width * std::min(p.radius[c.i], p.radius[c.j]) * s * (0.15 + 0.85 * t);
      const double reach = 0.5 * width_px / s + pad;
      if (std::max(ya, yb) + reach < view_y0 || std::min(ya, yb) - reach > view_y1) continue;
      const Shifts k = shifts(std::min(xa, xb) - reach, std::max(xa, xb) + reach, view_x0, view_x1, period);
      LineInstance l{};
      l.y0 = static_cast<float>((ya - vp.origin_y) * s);
      l.y1 = static_cast<float>((yb - vp.origin_y) * s);
      l.width = static_cast<float>(width_px);
      put_colour(l.rgba, touches_ball(p, c) ? kBallContactColour : force_colour(c.fn, fmax));
      for (long n = k.k_min; n <= k.k_max; ++n) {
        const double shift = static_cast<double>(n) * period - vp.origin_x;
        l.x0 = static_cast<float>((xa + shift) * s);
        l.x1 = static_cast<float>((xb + shift) * s);
        g.lines.push_back(l);
      }
    }
  }
  info_.disks = g.disks.size();
  info_.lines = g.lines.size();

  // GL.
  glViewport(0, 0, options.width, options.height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glClearColor(options.background.r / 255.f, options.background.g / 255.f,
               options.background.b / 255.f, options.background.a / 255.f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (clip_x0 > 0 || clip_x1 < options.width) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(clip_x0, 0, std::max(0, clip_x1 - clip_x0), options.height);
  }
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const float viewport[2] = {static_cast<float>(options.width), static_cast<float>(options.height)};

  if (!g.disks.empty()) {
    upload(g.disk_instances, g.disks.data(), g.disks.size() * sizeof(DiskInstance), g.disk_capacity);
    glUseProgram(g.disk_program);
    glUniform2fv(g.disk_viewport, 1, viewport);
    const Rgba oc = options.outline_colour;
    glUniform1f(g.disk_outline_px, options.outlines ? std::max(0.0f, options.outline_px) : 0.0f);
    glUniform4f(g.disk_outline_colour, oc.r / 255.f, oc.g / 255.f, oc.b / 255.f, oc.a / 255.f);
    glBindVertexArray(g.disk_vao);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(g.disks.size()));
  }
  if (!g.lines.empty()) {
    upload(g.line_instances, g.lines.data(), g.lines.size() * sizeof(LineInstance), g.line_capacity);
    glUseProgram(g.line_program);
    glUniform2fv(g.line_viewport, 1, viewport);
    glBindVertexArray(g.line_vao);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(g.lines.size()));
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  check_gl("while drawing a frame");
}

}  // namespace crater::render

