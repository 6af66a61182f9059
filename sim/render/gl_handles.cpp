#include "sim/render/gl_handles.h"

#include <cstdio>
#include <stdexcept>

namespace jointsim::sim::render_detail {
namespace {

std::string Hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", value);
  return text;
}

GlName CompileShader(GLenum type, const char* source, const std::string& what) {
  GlName shader(glCreateShader(type), [](GLuint s) { glDeleteShader(s); });
  const GLuint s = shader.get();
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error("OpenGL: compiling the " + what +
                             (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                             " shader: " + log);
  }
  return shader;
}

}  // namespace

OsMesaContext::OsMesaContext(int width_px, int height_px)
    : pixels_(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * 4),
      width_(width_px),
      height_(height_px) {
  // The default framebuffer only receives the resolved image: no depth or stencil there.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesa: cannot create an OpenGL 3.3 core-profile context (is libosmesa6 installed?)");
  }
  MakeCurrent();
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(context_); }

bool OsMesaContext::TryMakeCurrent() noexcept {
  return OSMesaGetCurrentContext() == context_ ||
         OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

void OsMesaContext::MakeCurrent() {
  if (!TryMakeCurrent()) {
    throw std::runtime_error("OSMesa: cannot make the context current (" + std::to_string(width_) +
                             " x " + std::to_string(height_) + ")");
  }
}

GlName NewBuffer() {
  GLuint name = 0;
  glGenBuffers(1, &name);
  return {name, [](GLuint n) { glDeleteBuffers(1, &n); }};
}

GlName NewVertexArray() {
  GLuint name = 0;
  glGenVertexArrays(1, &name);
  return {name, [](GLuint n) { glDeleteVertexArrays(1, &n); }};
}

GlName NewFramebuffer() {
  GLuint name = 0;
  glGenFramebuffers(1, &name);
  return {name, [](GLuint n) { glDeleteFramebuffers(1, &n); }};
}

GlName NewRenderbuffer() {
  GLuint name = 0;
  glGenRenderbuffers(1, &name);
  return {name, [](GLuint n) { glDeleteRenderbuffers(1, &n); }};
}

GlName LinkProgram(const char* vertex_source, const char* fragment_source,
                   const std::string& what) {
  const GlName vs = CompileShader(GL_VERTEX_SHADER, vertex_source, what);
  const GlName fs = CompileShader(GL_FRAGMENT_SHADER, fragment_source, what);
  GlName program(glCreateProgram(), [](GLuint p) { glDeleteProgram(p); });
  glAttachShader(program.get(), vs.get());
  glAttachShader(program.get(), fs.get());
  glLinkProgram(program.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {};
    glGetProgramInfoLog(program.get(), sizeof log, nullptr, log);
    throw std::runtime_error("OpenGL: linking the " + what + " program: " + log);
  }
  return program;
}

void CheckGl(const std::string& what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + Hex(error) + ": " + what);
}

}  // namespace jointsim::sim::render_detail
