#include "render/edge_filter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace offroad::render {

namespace {

// Contrast below which a neighbourhood is left alone: an absolute floor (dark areas) and a share
// of the brightest neighbour (bright areas), both on luminance in [0, 1].
constexpr float kContrastFloor = 0.04f;
constexpr float kContrastShare = 0.12f;
// The edge direction is scaled so that its smaller component is about one pixel, and clamped so
// that the taps reach at most this many pixels along an almost straight edge.
constexpr float kSpanMax = 6.0f;

struct Rgb {
  float r, g, b;
};

}  // namespace

void smooth_edges(const std::vector<std::uint8_t>& src, int w, int h, std::vector<float>& luma, Frame& out) {
  out.width = w;
  out.height = h;
  out.rgb = src;  // the pixels the filter leaves, and the frame's size
  luma.resize(static_cast<std::size_t>(w) * h);
  // Luminance by table: three lookups and two additions a pixel.
  static const auto tables = [] {
    std::array<std::array<float, 256>, 3> t{};
    for (int v = 0; v < 256; ++v) {
      t[0][v] = 0.299f * v / 255.0f;
      t[1][v] = 0.587f * v / 255.0f;
      t[2][v] = 0.114f * v / 255.0f;
    }
    return t;
  }();
  for (std::size_t i = 0; i < luma.size(); ++i)
    luma[i] = tables[0][src[3 * i]] + tables[1][src[3 * i + 1]] + tables[2][src[3 * i + 2]];

  auto sample = [&](float x, float y) {  // bilinear, clamped to the frame
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(x), w - 2), y0 = std::min(static_cast<int>(y), h - 2);
    const float fx = x - x0, fy = y - y0;
    const std::uint8_t* p00 = &src[(static_cast<std::size_t>(y0) * w + x0) * 3];
    const std::uint8_t* p10 = p00 + 3;
    const std::uint8_t* p01 = p00 + 3 * static_cast<std::size_t>(w);
    const std::uint8_t* p11 = p01 + 3;
    const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
    return Rgb{w00 * p00[0] + w10 * p10[0] + w01 * p01[0] + w11 * p11[0],
               w00 * p00[1] + w10 * p10[1] + w01 * p01[1] + w11 * p11[1],
               w00 * p00[2] + w10 * p10[2] + w01 * p01[2] + w11 * p11[2]};
  };

  for (int y = 1; y + 1 < h; ++y) {
    const float* row = &luma[static_cast<std::size_t>(y) * w];
    const float* up = row - w;  // the row above on screen
    const float* down = row + w;
    for (int x = 1; x + 1 < w; ++x) {
      const float m = row[x], nw = up[x - 1], ne = up[x + 1], sw = down[x - 1], se = down[x + 1];
      const float lo = std::min({m, nw, ne, sw, se}), hi = std::max({m, nw, ne, sw, se});
      if (hi - lo < std::max(kContrastFloor, kContrastShare * hi)) continue;
      // Along the edge: perpendicular to the luminance gradient of the diagonal neighbours
      // (screen y grows downwards here).
      float ax = (nw + ne) - (sw + se);
      float ay = (nw + sw) - (ne + se);
      const float bias = std::max(0.03f * (nw + ne + sw + se), 1.0f / 128.0f);
      const float scale = 1.0f / (std::min(std::abs(ax), std::abs(ay)) + bias);
      ax = std::clamp(ax * scale, -kSpanMax, kSpanMax);
      ay = std::clamp(ay * scale, -kSpanMax, kSpanMax);
      const Rgb a = sample(x - ax / 6.0f, y - ay / 6.0f), b = sample(x + ax / 6.0f, y + ay / 6.0f);
      const Rgb c = sample(x - ax * 0.5f, y - ay * 0.5f), d = sample(x + ax * 0.5f, y + ay * 0.5f);
      const Rgb near{0.5f * (a.r + b.r), 0.5f * (a.g + b.g), 0.5f * (a.b + b.b)};
      const Rgb wide{0.5f * near.r + 0.25f * (c.r + d.r), 0.5f * near.g + 0.25f * (c.g + d.g),
                     0.5f * near.b + 0.25f * (c.b + d.b)};
      const float lw = (0.299f * wide.r + 0.587f * wide.g + 0.114f * wide.b) * (1.0f / 255.0f);
      const Rgb& pick = (lw < lo || lw > hi) ? near : wide;
      std::uint8_t* o = out.pixel(x, y);
      o[0] = static_cast<std::uint8_t>(std::lround(pick.r));
      o[1] = static_cast<std::uint8_t>(std::lround(pick.g));
      o[2] = static_cast<std::uint8_t>(std::lround(pick.b));
    }
  }
}

}  // namespace offroad::render
