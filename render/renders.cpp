#include "render/renders.hpp"

#include <fmt/format.h>
#include <stb/stb_easy_font.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <numeric>

#include "render/canvas.hpp"

namespace pendular::render {
namespace {

using Vec2 = Eigen::Vector2f;
using Vec3d = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4f;

Rgb rgb(const float (&c)[3]) { return {c[0], c[1], c[2]}; }
const Rgb ink(0.10f, 0.10f, 0.12f);
const Rgb outline_grey(0.35f, 0.35f, 0.38f);

struct Box {
  Vec3d lo = Vec3d::Constant(1e300), hi = Vec3d::Constant(-1e300);
  void add(const Vec3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return lo.x() > hi.x(); }
};

// Where the scene goes on the canvas: everything above the legend band.
struct Region {
  int x = 0, y = 0, width = 0, height = 0;  // canvas pixels, y from the top
};

struct Camera {
  Mat4 view = Mat4::Identity(), projection = Mat4::Identity();  // projection includes the region mapping
  bool perspective = false;
  int canvas_width = 0, canvas_height = 0;
  double metres_per_pixel = 0;  // at the focus; exact everywhere for orthographic cameras
  Vec3d forward = Vec3d::UnitY();

  // Canvas pixel of a world point (x right, y down); false when behind a perspective camera.
  bool pixel(const Vec3d& p, Vec2& out) const {
    const Eigen::Vector4f clip = projection * view * Eigen::Vector4f(float(p.x()), float(p.y()), float(p.z()), 1.0f);
    if (clip.w() <= 0) return false;
    out = {0.5f * (clip.x() / clip.w() + 1.0f) * float(canvas_width),
           0.5f * (1.0f - clip.y() / clip.w()) * float(canvas_height)};
    return true;
  }
};

Mat4 look_at(const Vec3d& eye, const Vec3d& target, const Vec3d& up_hint) {
  const Vec3d f = (target - eye).normalized();
  const Vec3d s = f.cross(up_hint).normalized();
  const Vec3d u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.cast<float>().transpose();
  m.block<1, 3>(1, 0) = u.cast<float>().transpose();
  m.block<1, 3>(2, 0) = -f.cast<float>().transpose();
  m(0, 3) = -float(s.dot(eye));
  m(1, 3) = -float(u.dot(eye));
  m(2, 3) = float(f.dot(eye));
  return m;
}

Mat4 orthographic(double l, double r, double b, double t, double n, double f) {
  Mat4 m = Mat4::Identity();
  m(0, 0) = float(2 / (r - l));
  m(1, 1) = float(2 / (t - b));
  m(2, 2) = float(-2 / (f - n));
  m(0, 3) = float(-(r + l) / (r - l));
  m(1, 3) = float(-(t + b) / (t - b));
  m(2, 3) = float(-(f + n) / (f - n));
  return m;
}

Mat4 perspective(double fovy, double aspect, double n, double f) {
  const double c = 1.0 / std::tan(0.5 * fovy);
  Mat4 m = Mat4::Zero();
  m(0, 0) = float(c / aspect);
  m(1, 1) = float(c);
  m(2, 2) = float((f + n) / (n - f));
  m(2, 3) = float(2 * f * n / (n - f));
  m(3, 2) = -1.0f;
  return m;
}

Camera fit_camera(const ViewOptions& options, const Box& box, const Region& region, int canvas_width,
                  int canvas_height) {
  Camera cam;
  cam.canvas_width = canvas_width;
  cam.canvas_height = canvas_height;
  const Vec3d center = 0.5 * (box.lo + box.hi);
  const double extent = std::max((box.hi - box.lo).norm(), 1e-9);
  Vec3d up = Vec3d::UnitZ();
  switch (options.camera) {
    case CameraKind::front:
      cam.forward = Vec3d::UnitY();
      break;  // looking along +y: x right, z up
    case CameraKind::top:
      cam.forward = -Vec3d::UnitZ();
      up = Vec3d::UnitY();
      break;
    case CameraKind::orbit: {
      const double az = options.azimuth_deg * std::numbers::pi / 180,
                   el = options.elevation_deg * std::numbers::pi / 180;
      cam.forward = -Vec3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      cam.perspective = true;
      break;
    }
  }
  const double aspect = double(region.width) / double(region.height);
  if (!cam.perspective) {
    cam.view = look_at(center - 2 * extent * cam.forward, center, up);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (int k = 0; k < 8; ++k) {
      const Vec3d corner((k & 1) ? box.hi.x() : box.lo.x(), (k & 2) ? box.hi.y() : box.lo.y(),
                         (k & 4) ? box.hi.z() : box.lo.z());
      const Eigen::Vector3f v =
          (cam.view * Eigen::Vector4f(float(corner.x()), float(corner.y()), float(corner.z()), 1)).head<3>();
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    double hx = 0.52 * std::max(double(hi.x() - lo.x()), 1e-9), hy = 0.52 * std::max(double(hi.y() - lo.y()), 1e-9);
    if (hx / hy < aspect)
      hx = hy * aspect;
    else
      hy = hx / aspect;
    const double cx = 0.5 * (lo.x() + hi.x()), cy = 0.5 * (lo.y() + hi.y());
    cam.projection = orthographic(cx - hx, cx + hx, cy - hy, cy + hy, -hi.z() - 0.1 * extent, -lo.z() + 0.1 * extent);
    cam.metres_per_pixel = 2 * hx / region.width;
  } else {
    const double radius = 0.5 * extent, fovy = 30.0 * std::numbers::pi / 180;
    const double distance = 0.9 * radius / std::sin(0.5 * std::min(fovy, fovy * aspect));
    cam.view = look_at(center - distance * cam.forward, center, up);
    cam.projection =
        perspective(fovy, aspect, std::max(distance - 1.5 * radius, 0.02 * distance), distance + 1.5 * radius);
    cam.metres_per_pixel = 2 * distance * std::tan(0.5 * fovy) / region.height;
  }
  // Map the full clip square onto the region: x' = sx x + tx w in clip space.
  const double x0 = 2.0 * region.x / canvas_width - 1, x1 = 2.0 * (region.x + region.width) / canvas_width - 1;
  const double y1 = 1 - 2.0 * region.y / canvas_height, y0 = 1 - 2.0 * (region.y + region.height) / canvas_height;
  Mat4 to_region = Mat4::Identity();
  to_region(0, 0) = float(0.5 * (x1 - x0));
  to_region(0, 3) = float(0.5 * (x1 + x0));
  to_region(1, 1) = float(0.5 * (y1 - y0));
  to_region(1, 3) = float(0.5 * (y1 + y0));
  cam.projection = to_region * cam.projection;
  return cam;
}

// Flat 2-D drawing in canvas pixels, collected and drawn in order.
class Overlay {
 public:
  explicit Overlay(float text_scale) : text_scale_(text_scale) {}
  void triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Rgb& colour) {
    vertices.insert(vertices.end(), {a, b, c});
    colours.insert(colours.end(), {colour, colour, colour});
  }
  void rect(float x0, float y0, float x1, float y1, const Rgb& colour) {
    triangle({x0, y0}, {x1, y0}, {x1, y1}, colour);
    triangle({x0, y0}, {x1, y1}, {x0, y1}, colour);
  }
  void segment(const Vec2& a, const Vec2& b, float width, const Rgb& colour) {
    Vec2 d = b - a;
    if (d.norm() < 1e-6f) return;
    d.normalize();
    const Vec2 n = Vec2(-d.y(), d.x()) * (0.5f * width);
    triangle(a + n, b + n, b - n, colour);
    triangle(a + n, b - n, a - n, colour);
  }
  void dashed(const Vec2& a, const Vec2& b, float width, float dash, const Rgb& colour) {
    const float length = (b - a).norm();
    for (float s = 0; s < length; s += 2 * dash)
      segment(a + (b - a) * (s / length), a + (b - a) * (std::min(s + dash, length) / length), width, colour);
  }
  // stb_easy_font: a public-domain 7-pixel vector font drawn as quads, scaled here.
  float text(float x, float y, const std::string& line, const Rgb& colour, float scale = 1) {
    std::string copy = line;
    std::vector<char> quads(600 * line.size() + 600);
    unsigned char rgba[4] = {255, 255, 255, 255};
    const int count = stb_easy_font_print(0, 0, copy.data(), rgba, quads.data(), static_cast<int>(quads.size()));
    const float s = text_scale_ * scale;
    for (int q = 0; q < count; ++q) {
      Vec2 corner[4];
      for (int k = 0; k < 4; ++k) {
        float xy[2];
        std::memcpy(xy, quads.data() + 16 * (4 * q + k), sizeof xy);
        corner[k] = {x + s * xy[0], y + s * xy[1]};
      }
      triangle(corner[0], corner[1], corner[2], colour);
      triangle(corner[0], corner[2], corner[3], colour);
    }
    return s * float(stb_easy_font_width(copy.data()));
  }
  float text_width(const std::string& line, float scale = 1) const {
    std::string copy = line;
    return text_scale_ * scale * float(stb_easy_font_width(copy.data()));
  }
  float line_height(float scale = 1) const { return 12.0f * text_scale_ * scale; }
  void draw(Canvas& canvas) const { canvas.pixel_triangles(vertices, colours); }

  std::vector<Vec2> vertices;
  std::vector<Rgb> colours;

 private:
  float text_scale_;
};

Box scene_box(const SnapshotScene& scene, const ViewOptions& view) {
  Box box;
  for (std::size_t i = 0; i < scene.position.size(); ++i) {
    const Vec3d& p = scene.position[i];
    if (view.slab && !view.slab->contains(p.y())) continue;
    box.add(p - Vec3d::Constant(scene.radius[i]));
    box.add(p + Vec3d::Constant(scene.radius[i]));
  }
  if (scene.cell) {
    const CellOutline& c = *scene.cell;
    const double top = c.lid_height > 0 ? c.lid_height : c.lower_height + c.upper_ring_height;
    box.add({-c.radius, -c.radius, 0});
    box.add({c.radius + c.ring_offset, c.radius, top + 0.12 * c.radius});  // room for the shear arrow
  }
  if (view.slab && view.camera == CameraKind::front) {  // the slab's own depth, not the cell's
    box.lo.y() = std::max(box.lo.y(), view.slab->center - 0.5 * view.slab->thickness);
    box.hi.y() = std::min(box.hi.y(), view.slab->center + 0.5 * view.slab->thickness);
  }
  if (box.empty()) throw ImageError("render: nothing to draw (no grain in the chosen slab and no cell)");
  return box;
}

void world_segment(Overlay& o, const Camera& cam, const Vec3d& a, const Vec3d& b, float width, const Rgb& colour,
                   float dash = 0) {
  Vec2 pa, pb;
  if (!cam.pixel(a, pa) || !cam.pixel(b, pb)) return;
  if (dash > 0)
    o.dashed(pa, pb, width, dash, colour);
  else
    o.segment(pa, pb, width, colour);
}

// The split cylinder, the lid, the shear plane and the shear direction.
void draw_cell(Overlay& o, const Camera& cam, const CellOutline& c, float unit) {
  const int segments = 96;
  auto circle = [&](double x0, double z, float width, const Rgb& colour) {
    for (int k = 0; k < segments; ++k) {
      const double a0 = 2 * std::numbers::pi * k / segments, a1 = 2 * std::numbers::pi * (k + 1) / segments;
      world_segment(o, cam, {x0 + c.radius * std::cos(a0), c.radius * std::sin(a0), z},
                    {x0 + c.radius * std::cos(a1), c.radius * std::sin(a1), z}, width, colour);
    }
  };
  const double upper_top = c.lower_height + c.upper_ring_height;
  circle(0, 0, 1.5f * unit, outline_grey);
  circle(0, c.lower_height, 1.5f * unit, outline_grey);
  circle(c.ring_offset, c.lower_height, 1.5f * unit, outline_grey);
  circle(c.ring_offset, upper_top, 1.5f * unit, outline_grey);
  // Silhouette generators: where the wall's normal is perpendicular to the viewing direction.
  const Vec3d f = cam.forward;
  if (std::hypot(f.x(), f.y()) > 1e-6) {
    const double phi = std::atan2(f.y(), f.x()) + 0.5 * std::numbers::pi;
    for (const double a : {phi, phi + std::numbers::pi}) {
      const double x = c.radius * std::cos(a), y = c.radius * std::sin(a);
      world_segment(o, cam, {x, y, 0}, {x, y, c.lower_height}, 1.5f * unit, outline_grey);
      world_segment(o, cam, {x + c.ring_offset, y, c.lower_height}, {x + c.ring_offset, y, upper_top}, 1.5f * unit,
                    outline_grey);
    }
  }
  if (c.lid_height > 0) circle(c.ring_offset, c.lid_height, 3.0f * unit, ink);
  // The shear plane's trace in the vertical plane y = 0, dashed, and the ring's direction of motion.
  const double overhang = 0.15 * c.radius;
  world_segment(o, cam, {-c.radius - overhang, 0, c.lower_height},
                {c.radius + c.ring_offset + overhang, 0, c.lower_height}, 1.5f * unit, ink, 6 * unit);
  Vec2 label;
  if (cam.pixel({c.radius + c.ring_offset + overhang, 0, c.lower_height}, label))
    o.text(label.x() + 4 * unit, label.y() - 4 * unit, "shear plane", ink, 0.85f);
  const double arrow_z = (c.lid_height > 0 ? c.lid_height : upper_top) + 0.07 * c.radius;
  const Vec3d tail(c.ring_offset - 0.35 * c.radius, 0, arrow_z), head(c.ring_offset + 0.35 * c.radius, 0, arrow_z);
  Vec2 pt, ph;
  if (cam.pixel(tail, pt) && cam.pixel(head, ph) && (ph - pt).norm() > 1) {
    o.segment(pt, ph, 2.5f * unit, ink);
    const Vec2 d = (ph - pt).normalized(), n(-d.y(), d.x());
    o.triangle(ph + 4 * unit * d, ph - 8 * unit * d + 5 * unit * n, ph - 8 * unit * d - 5 * unit * n, ink);
    o.text(ph.x() + 10 * unit, ph.y() - 5 * unit, "shear (x)", ink, 0.85f);
  }
}

// A round length near a fifth of the view's width, for the scale bar.
double scale_bar_length(double view_width) {
  const double target = 0.2 * view_width;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

std::string metres(double value) { return fmt::format("{:.3g} mm", value * 1e3); }

std::string header(const std::string& title, const SnapshotScene& scene) {
  std::string h = title;
  if (!scene.label.empty()) h += "  |  " + scene.label;
  return h +
         fmt::format("  |  shear distance {:.2f} mm  |  w = {:.4g}", scene.shear_distance * 1e3, scene.water_content);
}

std::string selection(const ViewOptions& view) {
  if (view.slab)
    return fmt::format("slab y = {:.2f} mm +- {:.2f} mm", view.slab->center * 1e3, 0.5e3 * view.slab->thickness);
  if (view.cutaway_y) return fmt::format("cut away y < {:.2f} mm", *view.cutaway_y * 1e3);
  return "whole sample";
}

struct Layout {
  int supersample;
  float unit;  // one output pixel in canvas pixels
  int legend_lines;
  Region scene;
  float legend_top;
  static constexpr float text_scale = 1.5f, line_step = 12.0f * text_scale + 4.0f;  // output pixels
  float dy() const { return line_step * unit; }
  Layout(const ViewOptions& view, int lines)
      : supersample(std::max(view.supersample, 1)), unit(float(supersample)), legend_lines(lines) {
    const int w = view.width * supersample, h = view.height * supersample;
    const int legend = int(unit * (line_step * float(lines) + 16.0f));
    if (view.width < 200 || view.height < 200) throw ImageError("render: the image must be at least 200 x 200 pixels");
    scene = {0, 0, w, h - legend};
    legend_top = float(h - legend);
  }
};

void draw_legend_frame(Overlay& o, const Layout& layout, const ViewOptions& view) {
  const float w = float(view.width * layout.supersample);
  o.rect(0, layout.legend_top, w, layout.legend_top + 1.5f * layout.unit, ink);
}

// Scale bar at the end of the legend's row; orthographic views only (a perspective view has no one scale).
void draw_scale_bar(Overlay& o, const Camera& cam, const Layout& layout, const ViewOptions& view, float y) {
  if (cam.perspective) {
    const std::string label = "perspective: no scale bar";
    o.text(float(view.width * layout.supersample) - o.text_width(label) - 24 * layout.unit, y, label, ink);
    return;
  }
  const double length = scale_bar_length(cam.metres_per_pixel * layout.scene.width);
  const float px = float(length / cam.metres_per_pixel);
  const float x1 = float(view.width * layout.supersample) - 24 * layout.unit, x0 = x1 - px;
  o.rect(x0, y + 2 * layout.unit, x1, y + 7 * layout.unit, ink);
  const std::string label = "scale " + metres(length);
  o.text(x0 - o.text_width(label) - 10 * layout.unit, y, label, ink);
}

const char* footer =
    "pendular render: OSMesa off-screen OpenGL, text in stb_easy_font; frame: x = shear direction, z up (the paper's "
    "y)";

// Output-image pixel of a world point, for callers that annotate or test an image.
std::function<Eigen::Vector2d(const Eigen::Vector3d&)> projector(const Camera& cam, int supersample) {
  return [cam, supersample](const Eigen::Vector3d& p) {
    Vec2 at(-1e9f, -1e9f);
    cam.pixel(p, at);
    const double scale = 1.0 / double(supersample);
    return Eigen::Vector2d(scale * double(at.x()), scale * double(at.y()));
  };
}

Image finish(Canvas& canvas, const Overlay& overlay, int supersample) {
  overlay.draw(canvas);
  return downsample(canvas.read(), supersample);
}

using Clock = std::chrono::steady_clock;

}  // namespace

Image render_network(const SnapshotScene& scene, const NetworkOptions& network, const ViewOptions& view,
                     RenderStats* stats) {
  const auto t0 = Clock::now();
  if (scene.normal_force.size() != scene.pairs.size())
    throw ImageError("render: pairs and normal forces differ in number");
  if (!(network.weak_fraction >= 0) || !(network.max_width_px > 0))
    throw ImageError("render: weak fraction must be >= 0 and width > 0");
  const Layout layout(view, 5);
  Canvas canvas(view.width * layout.supersample, view.height * layout.supersample);
  canvas.clear(rgb(colours::background));
  const Camera cam = fit_camera(view, scene_box(scene, view), layout.scene, canvas.width(), canvas.height());

  // Means over the whole sample, as <f_n> in the paper; the slab only selects what is drawn.
  double sum_c = 0, sum_t = 0;
  std::size_t n_c = 0, n_t = 0;
  for (const double f : scene.normal_force) {
    if (f > 0)
      sum_c += f, ++n_c;
    else if (f < 0)
      sum_t -= f, ++n_t;
  }
  const double threshold_c = n_c ? network.weak_fraction * sum_c / double(n_c) : 0;
  const double threshold_t = n_t ? network.weak_fraction * sum_t / double(n_t) : 0;
  const bool want_c = network.kind != NetworkKind::tensile, want_t = network.kind != NetworkKind::compressive;
  std::vector<std::size_t> drawn;
  std::size_t left_out = 0;
  for (std::size_t q = 0; q < scene.pairs.size(); ++q) {
    const double f = scene.normal_force[q];
    if (f == 0 || (f > 0 && !want_c) || (f < 0 && !want_t)) continue;
    const Vec3d mid =
        0.5 * (scene.position[std::size_t(scene.pairs[q][0])] + scene.position[std::size_t(scene.pairs[q][1])]);
    if (view.slab && !view.slab->contains(mid.y())) continue;
    if (view.cutaway_y && mid.y() < *view.cutaway_y) continue;
    if (std::abs(f) < (f > 0 ? threshold_c : threshold_t)) {
      ++left_out;
      continue;
    }
    drawn.push_back(q);
  }
  // Weakest first so the strong chains lie on top; ties in index order.
  std::stable_sort(drawn.begin(), drawn.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(scene.normal_force[a]) < std::abs(scene.normal_force[b]);
  });
  double f_max = 0;
  for (const std::size_t q : drawn) f_max = std::max(f_max, std::abs(scene.normal_force[q]));

  Overlay o(Layout::text_scale * layout.unit);
  if (scene.cell) draw_cell(o, cam, *scene.cell, layout.unit);
  const float max_width = float(network.max_width_px) * layout.unit;
  for (const std::size_t q : drawn) {
    const double f = scene.normal_force[q];
    const float width = std::max(layout.unit, max_width * float(std::abs(f) / f_max));
    world_segment(o, cam, scene.position[std::size_t(scene.pairs[q][0])],
                  scene.position[std::size_t(scene.pairs[q][1])], width,
                  f > 0 ? rgb(colours::compressive) : rgb(colours::tensile));
  }

  draw_legend_frame(o, layout, view);
  const char* title = network.kind == NetworkKind::compressive ? "Compressive force network (Fig. 11a)"
                      : network.kind == NetworkKind::tensile   ? "Tensile force network (Fig. 11b)"
                                                               : "Compressive and tensile force networks (Fig. 11)";
  const float x = 16 * layout.unit, dy = layout.dy();
  float y = layout.legend_top + 10 * layout.unit;
  o.text(x, y, header(title, scene), ink);
  y += dy;
  std::string weak = "left out: |f_n| below " + fmt::format("{:g}", network.weak_fraction) + " x the mean of its kind:";
  if (want_c) weak += fmt::format(" {:.3g} N compressive", threshold_c);
  if (want_c && want_t) weak += ",";
  if (want_t) weak += fmt::format(" {:.3g} N tensile", threshold_t);
  o.text(x, y, fmt::format("{}  |  {} bonds drawn, {} weaker left out", selection(view), drawn.size(), left_out), ink);
  y += dy;
  o.text(x, y, weak, ink);
  y += dy;
  // Width key: the widest line and one half as wide, with their forces.
  float kx = x;
  kx += o.text(kx, y, "line width ~ |f_n|:", ink) + 12 * layout.unit;
  const float middle = y + 0.3f * o.line_height();
  for (const double share : {1.0, 0.5}) {
    o.rect(kx, middle - 0.5f * max_width * float(share), kx + 40 * layout.unit,
           middle + 0.5f * max_width * float(share), ink);
    kx += 46 * layout.unit;
    kx += o.text(kx, y, fmt::format("{:.3g} N", share * f_max), ink) + 18 * layout.unit;
  }
  if (network.kind == NetworkKind::combined) {
    o.rect(kx, y, kx + 14 * layout.unit, y + 8 * layout.unit, rgb(colours::compressive));
    kx += 20 * layout.unit;
    kx += o.text(kx, y, "compressive", ink) + 14 * layout.unit;
    o.rect(kx, y, kx + 14 * layout.unit, y + 8 * layout.unit, rgb(colours::tensile));
    kx += 20 * layout.unit;
    o.text(kx, y, "tensile", ink);
  }
  draw_scale_bar(o, cam, layout, view, y);
  y += dy;
  o.text(x, y, footer, outline_grey, 0.85f);
  Image image = finish(canvas, o, layout.supersample);
  if (stats) {
    *stats = {};
    stats->bonds_drawn = drawn.size();
    stats->bonds_left_out = left_out;
    stats->threshold_compressive = threshold_c;
    stats->threshold_tensile = threshold_t;
    stats->to_pixel = projector(cam, layout.supersample);
    stats->metres_per_pixel = cam.metres_per_pixel * layout.supersample;
    stats->seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return image;
}

namespace {

// Viridis, sampled at five stops (a perceptually uniform map that stays readable in grey).
Rgb viridis(double t) {
  static const Rgb stops[5] = {{0.267f, 0.005f, 0.329f},
                               {0.229f, 0.322f, 0.546f},
                               {0.128f, 0.567f, 0.551f},
                               {0.369f, 0.789f, 0.383f},
                               {0.993f, 0.906f, 0.144f}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int k = std::min(int(t), 3);
  const float a = float(t - k);
  return (1 - a) * stops[k] + a * stops[k + 1];
}

// Okabe-Ito colours for discrete classes (distinguishable with colour-vision deficiencies).
const Rgb class_colours[8] = {{0.90f, 0.62f, 0.00f}, {0.34f, 0.71f, 0.91f}, {0.00f, 0.62f, 0.45f},
                              {0.94f, 0.89f, 0.26f}, {0.00f, 0.45f, 0.70f}, {0.84f, 0.37f, 0.00f},
                              {0.80f, 0.47f, 0.65f}, {0.60f, 0.60f, 0.60f}};

}  // namespace

Image render_grains(const SnapshotScene& scene, const GrainOptions& grains, const ViewOptions& view,
                    RenderStats* stats) {
  const auto t0 = Clock::now();
  const std::size_t n = scene.position.size();
  if (scene.radius.size() != n) throw ImageError("render: positions and radii differ in number");
  // One value per grain, then its colour and the legend's key.
  std::vector<Rgb> colour(n);
  std::vector<std::pair<Rgb, std::string>> swatches;
  std::string title;
  double hi = 1;
  bool binned = false;
  std::string unit;
  switch (grains.colour) {
    case GrainColouring::size: {
      title = "Grains coloured by size";
      std::vector<double> classes(scene.radius);
      std::sort(classes.begin(), classes.end());
      classes.erase(
          std::unique(classes.begin(), classes.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * b; }),
          classes.end());
      binned = classes.size() > 8;
      if (binned) {  // a continuous law: six bins of equal count
        std::vector<double> sorted(scene.radius);
        std::sort(sorted.begin(), sorted.end());
        classes.clear();
        for (int k = 1; k < 6; ++k) classes.push_back(sorted[sorted.size() * std::size_t(k) / 6]);
        classes.push_back(sorted.back());
      }
      for (std::size_t i = 0; i < n; ++i) {
        const auto it = std::lower_bound(classes.begin(), classes.end(), scene.radius[i] * (1 - 1e-9));
        colour[i] = class_colours[std::min<std::size_t>(std::size_t(it - classes.begin()), 7)];
      }
      for (std::size_t k = 0; k < std::min<std::size_t>(classes.size(), 8); ++k)
        swatches.push_back({class_colours[k], fmt::format("d {} {:.3g} mm", binned ? "<=" : "=", 2e3 * classes[k])});
      break;
    }
    case GrainColouring::displacement: {
      title = "Grains coloured by displacement since the first snapshot";
      if (scene.displacement.size() != n)
        throw ImageError("render: this snapshot carries no displacement (colour by size or wet coordination)");
      hi = 0;
      for (const auto& d : scene.displacement) hi = std::max(hi, d.norm());
      hi = std::max(hi, 1e-12);
      for (std::size_t i = 0; i < n; ++i) colour[i] = viridis(scene.displacement[i].norm() / hi);
      unit = "mm";
      break;
    }
    case GrainColouring::wet_coordination: {
      title = "Grains coloured by wet coordination (bonds per grain)";
      std::vector<int> bonds(n, 0);
      for (std::size_t q = 0; q < scene.pairs.size(); ++q)
        if (q < scene.bond_volume.size() && scene.bond_volume[q] > 0)
          ++bonds[std::size_t(scene.pairs[q][0])], ++bonds[std::size_t(scene.pairs[q][1])];
      hi = std::max(1, *std::max_element(bonds.begin(), bonds.end()));
      for (std::size_t i = 0; i < n; ++i) colour[i] = viridis(bonds[i] / hi);
      break;
    }
  }
  std::vector<Eigen::Vector3f> centers;
  std::vector<float> radii;
  std::vector<Rgb> kept;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3d& p = scene.position[i];
    if (view.slab && !view.slab->contains(p.y())) continue;
    if (view.cutaway_y && p.y() < *view.cutaway_y) continue;
    centers.push_back(p.cast<float>());
    radii.push_back(float(scene.radius[i]));
    kept.push_back(colour[i]);
  }
  const Layout layout(view, 4);
  Canvas canvas(view.width * layout.supersample, view.height * layout.supersample);
  canvas.clear(rgb(colours::background));
  const Camera cam = fit_camera(view, scene_box(scene, view), layout.scene, canvas.width(), canvas.height());
  canvas.spheres(centers, radii, kept, cam.view, cam.projection, cam.perspective);

  Overlay o(Layout::text_scale * layout.unit);
  if (scene.cell) draw_cell(o, cam, *scene.cell, layout.unit);
  draw_legend_frame(o, layout, view);
  const float x = 16 * layout.unit, dy = layout.dy();
  float y = layout.legend_top + 10 * layout.unit;
  o.text(x, y, header(title, scene), ink);
  y += dy;
  o.text(x, y, fmt::format("{}  |  {} of {} grains drawn", selection(view), centers.size(), n), ink);
  y += dy;
  float kx = x;
  if (!swatches.empty()) {
    for (const auto& [c, label] : swatches) {
      o.rect(kx, y, kx + 14 * layout.unit, y + 8 * layout.unit, c);
      kx += 20 * layout.unit;
      kx += o.text(kx, y, label, ink) + 16 * layout.unit;
    }
  } else {  // a colour bar from 0 to the largest value
    kx += o.text(kx, y, unit.empty() ? "0" : "0 mm", ink) + 8 * layout.unit;
    const int steps = 64;
    const float bar = 220 * layout.unit;
    for (int k = 0; k < steps; ++k)
      o.rect(kx + bar * float(k) / steps, y, kx + bar * float(k + 1) / steps + 0.5f, y + 8 * layout.unit,
             viridis((k + 0.5) / steps));
    kx += bar + 8 * layout.unit;
    o.text(kx, y, unit.empty() ? fmt::format("{:g}", hi) : fmt::format("{:.3g} mm", hi * 1e3), ink);
  }
  draw_scale_bar(o, cam, layout, view, y);
  y += dy;
  o.text(x, y, footer, outline_grey, 0.85f);
  Image image = finish(canvas, o, layout.supersample);
  if (stats) {
    *stats = {};
    stats->grains_drawn = centers.size();
    stats->to_pixel = projector(cam, layout.supersample);
    stats->metres_per_pixel = cam.metres_per_pixel * layout.supersample;
    stats->seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return image;
}

}  // namespace pendular::render
