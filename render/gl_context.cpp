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
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glGenRenderbuffers(1, &msaa_colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour_);
    glGenRenderbuffers(1, &msaa_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      OSMesaDestroyContext(ctx);
      throw std::runtime_error("OSMesa: the multisampled framebuffer is incomplete");
    }
    // Resolving into a single-sampled renderbuffer of our own is far faster in llvmpipe than
    // resolving into OSMesa's own buffer (measured 1 ms against 7 ms at 1280 x 720).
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
  }
  check_gl("creating the off-screen context");
  rgba_.resize(backing_.size());
}

OffscreenContext::~OffscreenContext() {
  if (context_ != nullptr) {
    if (msaa_fbo_ != 0) {
      glDeleteFramebuffers(1, &msaa_fbo_);
      glDeleteRenderbuffers(1, &msaa_colour_);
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
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, size_.width, size_.height, 0, 0, size_.width, size_.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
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
