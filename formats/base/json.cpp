#include "formats/base/json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace spax {

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";  // JSON has no NaN or infinity
  char buffer[32];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;
  return std::string(buffer, ptr);
}

void Json::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
  }
}

Json& Json::begin_object() { separate(); out_ += "{"; first_.push_back(true); return *this; }
Json& Json::end_object() { out_ += "}"; first_.pop_back(); return *this; }
Json& Json::begin_array() { separate(); out_ += "["; first_.push_back(true); return *this; }
Json& Json::end_array() { out_ += "]"; first_.pop_back(); return *this; }

Json& Json::key(std::string_view name) {
  separate();
  write_string(name);
  out_ += ":";
  after_key_ = true;
  return *this;
}

Json& Json::value(std::string_view text) {
  separate();
  write_string(text);
  return *this;
}

void Json::write_string(std::string_view text) {
  out_ += '"';
  for (unsigned char c : text) {
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\r': out_ += "\\r"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out_ += buffer;
        } else {
          out_ += static_cast<char>(c);
        }
    }
  }
  out_ += '"';
}

Json& Json::value(double number) { separate(); out_ += json_number(number); return *this; }
Json& Json::value(bool flag) { separate(); out_ += flag ? "true" : "false"; return *this; }

Json& Json::raw(std::string_view json) {
  separate();
  while (!json.empty() && (json.back() == '\n' || json.back() == ' ')) json.remove_suffix(1);
  out_ += json;
  return *this;
}

Json& Json::numbers(const double* values, std::size_t count) {
  begin_array();
  for (std::size_t i = 0; i < count; ++i) value(values[i]);
  return end_array();
}

}  // namespace spax
