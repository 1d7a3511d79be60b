#pragma once
// An off-screen OpenGL canvas: an OSMesa context drawing into memory (no display, no GPU, no window),
// with the few primitives the renders need. Everything is drawn in one of two spaces: world space
// through a camera's view and projection, or pixel space (x right, y down from the top-left corner).
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "render/image.hpp"

namespace pendular::render {

using Rgb = Eigen::Vector3f;  // 0..1

class Canvas {
 public:
  Canvas(int width, int height);  // pixels of the drawing buffer; throws ImageError if OSMesa fails
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void clear(const Rgb& colour);

  // Lit spheres, ray-cast per pixel on camera-facing quads (impostors): exact silhouettes and depths
  // at six vertices a sphere. `perspective` says which ray model the projection implies.
  void spheres(const std::vector<Eigen::Vector3f>& centers, const std::vector<float>& radii,
               const std::vector<Rgb>& colours, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
               bool perspective);

  // Flat-coloured triangles in pixel space, drawn in order over what is there (no depth test).
  void pixel_triangles(const std::vector<Eigen::Vector2f>& vertices, const std::vector<Rgb>& colours);

  // The buffer as an image, top row first.
  Image read() const;

  // The context's GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer_name() const;

 private:
  struct Programs;
  int width_, height_;
  std::vector<unsigned char> buffer_;
  void* context_ = nullptr;
  std::unique_ptr<Programs> programs_;
};

// Box filter: each output pixel the rounded mean of factor x factor input pixels.
Image downsample(const Image& image, int factor);

}  // namespace pendular::render
