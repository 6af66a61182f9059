#pragma once
// Private to sim/render: the OSMesa context and OpenGL object names behind RAII wrappers. One
// header includes OpenGL (GL/osmesa.h with the core-profile prototypes libOSMesa exports), so
// nothing outside sim/render sees it.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <string>
#include <utility>
#include <vector>

namespace jointsim::sim::render_detail {

/// An OSMesa core-profile (3.3 or later) context drawing into a width x height RGBA buffer in
/// memory — the default framebuffer, rows bottom to top. Throws std::runtime_error when OSMesa
/// cannot create it.
class OsMesaContext {
 public:
  OsMesaContext(int width_px, int height_px);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes the context current on this thread (another renderer's may have been). Throws
  /// std::runtime_error when OSMesa refuses.
  void MakeCurrent();
  /// The same without throwing (for destructors); false when OSMesa refused.
  bool TryMakeCurrent() noexcept;
  /// The default framebuffer's pixels (valid after glFinish), row 0 at the bottom.
  const std::vector<unsigned char>& pixels() const { return pixels_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixels_;
  int width_ = 0;
  int height_ = 0;
};

/// An OpenGL object name and the function that deletes it; move-only.
class GlName {
 public:
  using Deleter = void (*)(GLuint);
  GlName() = default;
  GlName(GLuint name, Deleter deleter) : name_(name), deleter_(deleter) {}
  ~GlName() { Reset(); }
  GlName(GlName&& other) noexcept
      : name_(std::exchange(other.name_, 0)), deleter_(other.deleter_) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      Reset();
      name_ = std::exchange(other.name_, 0);
      deleter_ = other.deleter_;
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GLuint get() const { return name_; }

 private:
  void Reset() {
    if (name_ != 0 && deleter_ != nullptr) deleter_(name_);
    name_ = 0;
  }
  GLuint name_ = 0;
  Deleter deleter_ = nullptr;
};

GlName NewBuffer();
GlName NewVertexArray();
GlName NewFramebuffer();
GlName NewRenderbuffer();
/// Compiles and links a vertex and a fragment shader. Throws std::runtime_error with the log.
GlName LinkProgram(const char* vertex_source, const char* fragment_source, const std::string& what);

/// Throws std::runtime_error "OpenGL error 0x...: what" when glGetError reports one.
void CheckGl(const std::string& what);

}  // namespace jointsim::sim::render_detail
