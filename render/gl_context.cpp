#include "render/gl_context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>

namespace offroad::render {

namespace {
const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "unknown GL error";
  }
}
GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OpenGL: the resolve shader does not compile: ") + log);
  }
  return shader;
}

// A full-screen triangle from gl_VertexID (no vertex arrays), and the mean of a pixel's samples.
GLuint make_resolve_program() {
  static const char* vertex =
      "#version 150\n"
      "void main() {\n"
      "  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);\n"
      "  gl_Position = vec4(p, 0.0, 1.0);\n"
      "}\n";
  static const char* fragment =
      "#version 150\n"
      "uniform sampler2DMS image;\n"
      "uniform int samples;\n"
      "out vec4 colour;\n"
      "void main() {\n"
      "  ivec2 p = ivec2(gl_FragCoord.xy);\n"
      "  vec4 sum = vec4(0.0);\n"
      "  for (int i = 0; i < samples; ++i) sum += texelFetch(image, p, i);\n"
      "  colour = sum / float(samples);\n"
      "}\n";
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("OpenGL: the resolve shader does not link");
  return program;
}

}  // namespace

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw std::runtime_error(std::string("OpenGL error ") + gl_error_name(e) + " in " + where);
}

OffscreenContext::OffscreenContext(FrameSize size, int samples) : size_(size), samples_(samples) {
  // A compatibility profile: the fixed-function pipeline draws the scene, and GL 3.0 framebuffer
  // objects give multisampling.
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  context_ = ctx;
  backing_.assign(static_cast<std::size_t>(size.width) * size.height * 4, 0);
  if (!OSMesaMakeCurrent(ctx, backing_.data(), GL_UNSIGNED_BYTE, size.width, size.height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot bind the off-screen buffer");
  }
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples_ > max_samples) samples_ = max_samples;
  if (samples_ > 1) {
    // The samples go to a multisample texture, resolved by a small shader (resolve_samples):
    // llvmpipe's glBlitFramebuffer resolve costs about 7 ms a 1280 x 720 frame, the shader well
    // under one.
    glGenTextures(1, &msaa_colour_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, msaa_colour_);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA8, size.width, size.height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, msaa_colour_, 0);
    glGenRenderbuffers(1, &msaa_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      OSMesaDestroyContext(ctx);
      throw std::runtime_error("OSMesa: the multisampled framebuffer is incomplete");
    }
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glGenRenderbuffers(1, &resolve_colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      OSMesaDestroyContext(ctx);
      throw std::runtime_error("OSMesa: the resolve framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    resolve_program_ = make_resolve_program();
  }
  check_gl("creating the off-screen context");
  rgba_.resize(backing_.size());
}

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) {
    if (msaa_fbo_ != 0) {
      glDeleteProgram(resolve_program_);
      glDeleteFramebuffers(1, &msaa_fbo_);
      glDeleteTextures(1, &msaa_colour_);
      glDeleteRenderbuffers(1, &msaa_depth_);
      glDeleteFramebuffers(1, &resolve_fbo_);
      glDeleteRenderbuffers(1, &resolve_colour_);
    }
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
  }
}

void OffscreenContext::begin_frame() {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, size_.width, size_.height);
}

void OffscreenContext::read_frame(Frame& out) {
  if (msaa_fbo_ != 0) {
    // Average the samples of each pixel into the resolve buffer: one full-screen triangle.
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(resolve_program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, msaa_colour_);
    glUniform1i(glGetUniformLocation(resolve_program_, "samples"), samples_);
    glUniform1i(glGetUniformLocation(resolve_program_, "image"), 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glUseProgram(0);
    glPopAttrib();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size_.width, size_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("reading the frame");
  // GL rows run bottom to top; flip into `out`.
  out.width = size_.width;
  out.height = size_.height;
  out.rgb.resize(static_cast<std::size_t>(size_.width) * size_.height * 3);
  for (int y = 0; y < size_.height; ++y) {
    const std::uint8_t* src = &rgba_[static_cast<std::size_t>(size_.height - 1 - y) * size_.width * 4];
    std::uint8_t* dst = &out.rgb[static_cast<std::size_t>(y) * size_.width * 3];
    for (int x = 0; x < size_.width; ++x) {
      dst[3 * x + 0] = src[4 * x + 0];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace offroad::render
