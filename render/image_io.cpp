#include "render/image_io.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "stb_image_write.h"

namespace offroad::render {

void write_png(const Frame& frame, const std::string& path) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  if (stbi_write_png(tmp.c_str(), frame.width, frame.height, 3, frame.rgb.data(), frame.width * 3) == 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace offroad::render
