#include "formats/viewer/viewer_data.hpp"

#include <algorithm>

namespace spax {

std::string base64_floats(const std::vector<float>& values) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());  // little-endian, as Float32Array reads it
  const std::size_t n = values.size() * sizeof(float);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v = (bytes[i] << 16) | ((i + 1 < n ? bytes[i + 1] : 0) << 8) | (i + 2 < n ? bytes[i + 2] : 0);
    out += digits[(v >> 18) & 63], out += digits[(v >> 12) & 63];
    out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < n ? digits[v & 63] : '=';
  }
  return out;
}

std::vector<float> rgba_per_texel(std::size_t n, const std::function<void(std::size_t, float*)>& fill) {
  std::vector<float> v(4 * n, 0.0f);
  for (std::size_t t = 0; t < n; ++t) fill(t, &v[4 * t]);
  return v;
}

namespace {
std::size_t table_width(std::size_t entries) { return std::clamp<std::size_t>(entries, 1, kViewerTableWidth); }
}  // namespace

std::size_t vec4_table_bytes(std::size_t entries) {
  const std::size_t w = table_width(entries);
  return (entries + w - 1) / w * w * 4 * sizeof(float);
}

void write_vec4_table(Json& j, std::vector<float> values) {
  const std::size_t entries = values.size() / 4;
  values.resize(vec4_table_bytes(entries) / sizeof(float), 0.0f);
  j.begin_object().key("width").value(static_cast<double>(table_width(entries))).key("entries").value(static_cast<double>(entries));
  j.key("data").value(base64_floats(values)).end_object();
}

}  // namespace spax
