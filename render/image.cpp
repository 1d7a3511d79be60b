#include "render/image.hpp"

#include <png.h>
#include <unistd.h>

#include "store/safe_files.hpp"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace pendular::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp (C++ exceptions must not cross its C frames): the guarded
// functions below hold no object with a destructor between setjmp and the libpng calls.
struct PngErrors {
  char message[256] = "";
  std::jmp_buf jump{};
};
void on_png_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  std::longjmp(errors->jump, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// nullptr when written, the libpng message otherwise.
const char* write_guarded(std::FILE* out, const Image& image, PngErrors& errors) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_png_error, on_png_warning);
  if (!png) return "libpng could not allocate its structures";
  png_infop info = png_create_info_struct(png);
  if (setjmp(errors.jump)) {
    png_destroy_write_struct(&png, &info);
    return errors.message;
  }
  if (!info) png_error(png, "libpng could not allocate its structures");
  png_init_io(png, out);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgb.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

const char* read_header_guarded(png_structp png, png_infop info, std::FILE* in, PngErrors& errors, int& width,
                                int& height) {
  if (setjmp(errors.jump)) return errors.message;
  png_init_io(png, in);
  png_read_info(png, info);
  // Whatever the stored format, deliver 8-bit RGB.
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != 3 * static_cast<std::size_t>(png_get_image_width(png, info)))
    png_error(png, "unexpected row layout");
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  return nullptr;
}

const char* read_rows_guarded(png_structp png, png_infop info, PngErrors& errors, Image& image) {
  if (setjmp(errors.jump)) return errors.message;
  for (int y = 0; y < image.height; ++y)
    png_read_row(png, image.rgb.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width),
                 nullptr);
  png_read_end(png, info);
  return nullptr;
}

}  // namespace

void write_png(const std::filesystem::path& file, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw ImageError(file.string() + ": the image to write is empty or inconsistent");
  const std::filesystem::path temporary = file.string() + ".partial";
  std::string failure;
  {
    int descriptor = -1;
    try {  // created new, never through a link (store/safe_files.hpp)
      if (!file.parent_path().empty()) store::refuse_linked_directories(file.parent_path());
      store::clear_temporary(temporary);
      descriptor = store::create_new_file(temporary);
    } catch (const store::UnsafePath& e) {
      throw ImageError(e.what());
    }
    FileHandle out(::fdopen(descriptor, "wb"));
    if (!out) {
      ::close(descriptor);
      throw ImageError(temporary.string() + ": cannot open for writing: " + std::strerror(errno));
    }
    PngErrors errors;
    if (const char* message = write_guarded(out.get(), image, errors))
      failure = message;
    else if (std::fflush(out.get()) != 0 || std::ferror(out.get()))
      failure = std::string("write failed: ") + std::strerror(errno);
    if (std::fclose(out.release()) != 0 && failure.empty())
      failure = std::string("close failed: ") + std::strerror(errno);
  }
  if (!failure.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ImageError(temporary.string() + ": " + failure);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw ImageError(file.string() + ": cannot rename the finished image into place: " + ec.message());
}

Image read_png(const std::filesystem::path& file) {
  FileHandle in(std::fopen(file.c_str(), "rb"));
  if (!in) throw ImageError(file.string() + ": cannot open: " + std::strerror(errno));
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  struct Cleanup {
    png_structp* p;
    png_infop* i;
    ~Cleanup() {
      if (*p) png_destroy_read_struct(p, i, nullptr);
    }
  } cleanup{&png, &info};
  if (!info) throw ImageError(file.string() + ": libpng could not allocate its structures");
  int width = 0, height = 0;
  if (const char* message = read_header_guarded(png, info, in.get(), errors, width, height))
    throw ImageError(file.string() + ": " + message);
  Image image(width, height);
  if (const char* message = read_rows_guarded(png, info, errors, image))
    throw ImageError(file.string() + ": " + message);
  return image;
}

}  // namespace pendular::render
