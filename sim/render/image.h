#pragma once
// An RGBA image with rows top to bottom, as the renderer reads it back, and its PNG encoding
// (libpng).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/render/colour.h"

namespace jointsim::sim {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  ///< width * height * 4 bytes, row 0 at the top

  void Resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  }
  Rgba At(int x, int y) const {
    const uint8_t* p =
        rgba.data() +
        (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
  /// Alpha-blends colour over pixel (x, y); pixels outside the image are ignored.
  void Blend(int x, int y, Rgba colour);
};

/// PNG bytes of an image (RGB: frames are opaque). `out` is overwritten and its capacity
/// reused. Throws std::runtime_error when libpng fails.
void EncodePng(const Image& image, std::string* out);

/// Encodes and writes a PNG atomically (sim/common/atomic_file.h). `scratch` holds the encoded
/// bytes between calls. Throws std::runtime_error naming the path on failure.
void WritePng(const std::filesystem::path& path, const Image& image, std::string* scratch);

}  // namespace jointsim::sim
