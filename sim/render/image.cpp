#include "sim/render/image.h"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

#include "sim/common/atomic_file.h"

namespace jointsim::sim {
namespace {

// zlib level 3 with no row filter: on these flat-coloured frames the filters only cost time
// (a 1280 x 720 chase frame: ~16 ms and ~260 kB, against ~90 ms for stb_image_write).
constexpr int kZlibLevel = 3;

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void Flush(png_structp) {}

// libpng reports errors by longjmp to the setjmp in EncodePng; its default handler also prints
// the message, which is all the detail there is (out of memory, in practice).
void OnError(png_structp png, png_const_charp) { std::longjmp(png_jmpbuf(png), 1); }
void OnWarning(png_structp, png_const_charp) {}

}  // namespace

void Image::Blend(int x, int y, Rgba colour) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  uint8_t* p = rgba.data() +
               (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  const int a = colour.a;
  p[0] = static_cast<uint8_t>((colour.r * a + p[0] * (255 - a) + 127) / 255);
  p[1] = static_cast<uint8_t>((colour.g * a + p[1] * (255 - a) + 127) / 255);
  p[2] = static_cast<uint8_t>((colour.b * a + p[2] * (255 - a) + 127) / 255);
  p[3] = 255;
}

void EncodePng(const Image& image, std::string* out) {
  out->clear();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, &OnError, &OnWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("PNG encoding failed (" + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ")");
  }
  png_set_write_fn(png, out, &AppendBytes, &Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows are RGBA: the alpha byte is dropped
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgba.data() + static_cast<size_t>(y) * row);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
}

void WritePng(const std::filesystem::path& path, const Image& image, std::string* scratch) {
  EncodePng(image, scratch);
  WriteFileAtomically(path, *scratch);
}

}  // namespace jointsim::sim
