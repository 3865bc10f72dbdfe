#include "render/scene/false_colour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spax {
namespace {

// 3×5 glyphs, one row per 3 bits (msb left).
const char* glyph(char c) {
  switch (c) {
    case '0': return "\7\5\5\5\7";
    case '1': return "\2\6\2\2\7";
    case '2': return "\7\1\7\4\7";
    case '3': return "\7\1\3\1\7";
    case '4': return "\5\5\7\1\1";
    case '5': return "\7\4\7\1\7";
    case '6': return "\7\4\7\5\7";
    case '7': return "\7\1\1\2\2";
    case '8': return "\7\5\7\5\7";
    case '9': return "\7\5\7\1\7";
    case '.': return "\0\0\0\0\2";
    case 'd': return "\1\1\7\5\7";
    case 'E': return "\7\4\6\4\7";
    case '>': return "\4\2\1\2\4";
    default: return "\0\0\0\0\0";
  }
}

void draw_text(FalseColourImage& img, std::size_t x, std::size_t y, const std::string& text, int scale) {
  for (char c : text) {
    const char* g = glyph(c);
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col) {
        if (!((g[row] >> (2 - col)) & 1)) continue;
        for (int sy = 0; sy < scale; ++sy)
          for (int sx = 0; sx < scale; ++sx) {
            const std::size_t px = x + static_cast<std::size_t>(col * scale + sx), py = y + static_cast<std::size_t>(row * scale + sy);
            if (px >= img.width || py >= img.height) continue;
            for (int k = 0; k < 3; ++k) img.rgb[3 * (py * img.width + px) + k] = 255;
          }
      }
    x += static_cast<std::size_t>(4 * scale);
  }
}

}  // namespace

void false_colour(double t, std::uint8_t rgb[3]) {
  static const double stops[5][3] = {{48, 18, 59}, {40, 150, 230}, {40, 210, 90}, {250, 200, 40}, {150, 10, 5}};
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  for (int k = 0; k < 3; ++k) rgb[k] = static_cast<std::uint8_t>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
}

FalseColourImage false_colour_map(std::size_t width, std::size_t height, const std::vector<float>& values,
                                  const std::vector<bool>& valid, double max_value, double tick, const std::string& label) {
  const int scale = std::max<int>(1, static_cast<int>(width / 160));
  const std::size_t legend = static_cast<std::size_t>(22 * scale);
  FalseColourImage img{width, height + legend, std::vector<std::uint8_t>(width * (height + legend) * 3, 24)};
  for (std::size_t i = 0; i < width * height; ++i) {
    std::uint8_t* p = &img.rgb[3 * i];
    if (!valid[i]) {
      p[0] = p[1] = p[2] = 96;
      continue;
    }
    false_colour(values[i] / max_value, p);
  }
  // Colour bar with ticks and labels beneath the map.
  const std::size_t x0 = width / 10, x1 = width - width / 10, bar_top = height + static_cast<std::size_t>(3 * scale),
                    bar_bottom = bar_top + static_cast<std::size_t>(6 * scale);
  for (std::size_t y = bar_top; y < bar_bottom; ++y)
    for (std::size_t x = x0; x < x1; ++x) false_colour(static_cast<double>(x - x0) / static_cast<double>(x1 - x0 - 1), &img.rgb[3 * (y * width + x)]);
  for (double v = 0; v <= max_value + 1e-9; v += tick) {
    const std::size_t x = x0 + static_cast<std::size_t>(std::lround(v / max_value * static_cast<double>(x1 - x0 - 1)));
    char text[16];
    std::snprintf(text, sizeof text, v + tick > max_value + 1e-9 ? ">%g" : "%g", v);
    const std::size_t w = static_cast<std::size_t>(4 * scale) * std::string(text).size();
    draw_text(img, x > w / 2 ? x - w / 2 : 0, bar_bottom + static_cast<std::size_t>(2 * scale), text, scale);
  }
  draw_text(img, 2, bar_top, label, scale);
  return img;
}

}  // namespace spax
