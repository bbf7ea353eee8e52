#include "render/image_io.h"

#include <stdexcept>

#include "render/output_file.h"
#include "stb_image_write.h"

namespace offroad::render {

void write_png(const Frame& frame, const std::string& path) {
  // Encoded in memory, then written whole through a checked temporary (stb does not check its writes).
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, frame.width, frame.height, 3, frame.rgb.data(), frame.width * 3) == 0)
    throw std::runtime_error("cannot encode " + path);
  write_file_whole(path, png);
}

}  // namespace offroad::render
