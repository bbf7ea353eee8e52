// PNG frames.
#pragma once

#include <string>

#include "render/gl_context.h"

namespace offroad::render {

// Writes `frame` as a PNG, atomically (temporary name, then rename). Throws std::runtime_error.
void write_png(const Frame& frame, const std::string& path);

}  // namespace offroad::render
