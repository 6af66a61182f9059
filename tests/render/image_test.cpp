// Images: blending, and PNG bytes that decode back to the same pixels.

#include "sim/render/image.h"

#include <gtest/gtest.h>
#include <unistd.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace jointsim::sim {
namespace {

Image Gradient(int w, int h) {
  Image image;
  image.Resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.rgba.data() + 4 * (y * w + x);
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>(x ^ y);
      p[3] = 255;
    }
  }
  return image;
}

TEST(Image, BlendMixesByAlphaAndIgnoresOutsidePixels) {
  Image image;
  image.Resize(2, 1);
  std::fill(image.rgba.begin(), image.rgba.end(), uint8_t{0});
  image.Blend(0, 0, {255, 100, 0, 255});
  EXPECT_EQ(image.At(0, 0), (Rgba{255, 100, 0, 255}));
  image.Blend(1, 0, {200, 0, 100, 128});
  EXPECT_EQ(image.At(1, 0), (Rgba{100, 0, 50, 255}));
  image.Blend(5, 0, {1, 2, 3, 255});
  image.Blend(-1, 0, {1, 2, 3, 255});
}

TEST(Image, PngRoundTrip) {
  const Image image = Gradient(37, 21);  // odd sizes, opaque
  std::string png;
  EncodePng(image, &png);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  int w = 0, h = 0, channels = 0;
  unsigned char* decoded =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                            static_cast<int>(png.size()), &w, &h, &channels, 4);
  ASSERT_NE(decoded, nullptr);
  EXPECT_EQ(w, 37);
  EXPECT_EQ(h, 21);
  EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.end(), decoded));
  stbi_image_free(decoded);
}

TEST(Image, WritePngWritesTheFileAtomically) {
  const auto dir =
      std::filesystem::path(::testing::TempDir()) / ("jointsim_image_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string scratch;
  WritePng(dir / "frame.png", Gradient(16, 16), &scratch);
  std::ifstream in(dir / "frame.png", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(bytes, scratch);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);  // no temporary left
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jointsim::sim
