#pragma once
// An RGB image in memory and its PNG file (libpng). Files are written under a temporary name and
// renamed when complete; no time stamp or other varying chunk is written, so the same pixels give
// the same bytes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace pendular::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}
  std::array<std::uint8_t, 3> pixel(int x, int y) const {
    const std::size_t at =
        3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[at], rgb[at + 1], rgb[at + 2]};
  }
};

class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_png(const std::filesystem::path& file, const Image& image);  // throws ImageError naming the file
Image read_png(const std::filesystem::path& file);

}  // namespace pendular::render
