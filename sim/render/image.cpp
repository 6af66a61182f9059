#include "sim/render/image.h"

#include <stdexcept>

#include "sim/output/atomic_file.h"

// The one translation unit that compiles stb_image_write (libstb-dev's header).
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace jointsim::sim {
namespace {

// zlib level for the frames: level 1 deflates a 1280 x 720 frame several times faster than
// stb's default 8, for files about a fifth larger.
constexpr int kPngCompressionLevel = 1;

void AppendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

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
  stbi_write_png_compression_level = kPngCompressionLevel;
  if (stbi_write_png_to_func(&AppendBytes, out, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0) {
    throw std::runtime_error("PNG encoding failed (" + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ")");
  }
}

void WritePng(const std::filesystem::path& path, const Image& image, std::string* scratch) {
  EncodePng(image, scratch);
  WriteFileAtomically(path, *scratch);
}

}  // namespace jointsim::sim
