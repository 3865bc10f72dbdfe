#include "cli/number_arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "spectral/error.hpp"

namespace spax::cli {

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    out.push_back(text.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

double parse_real(const std::string& text, const std::string& option) {
  double v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    throw InputError(option + ": '" + text + "' is not a finite number");
  return v;
}

std::size_t parse_count(const std::string& text, const std::string& option) {
  std::size_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw InputError(option + ": '" + text + "' is not a whole number");
  return v;
}

std::vector<double> parse_reals(const std::string& text, std::size_t count, const std::string& option) {
  const auto parts = split_list(text);
  if (parts.size() != count)
    throw InputError(option + ": '" + text + "' needs " + std::to_string(count) + " comma-separated numbers");
  std::vector<double> out;
  for (const auto& p : parts) out.push_back(parse_real(p, option));
  return out;
}

std::pair<std::size_t, std::size_t> parse_size(const std::string& text, const std::string& option) {
  const auto parts = split_list(text, 'x');
  if (parts.size() != 2) throw InputError(option + ": '" + text + "' must be WIDTHxHEIGHT, e.g. 512x512");
  return {parse_count(parts[0], option), parse_count(parts[1], option)};
}

std::vector<DirectionRing> parse_ring_sampling(const std::string& text, const std::string& option) {
  if (text == "dome1") return dome1_rings();
  std::vector<DirectionRing> rings;
  for (const std::string& item : split_list(text)) {
    const std::vector<std::string> parts = split_list(item, ':');
    if (parts.size() != 2 && parts.size() != 3)
      throw InputError(option + " '" + text + "': ring '" + item + "' is not inclination:count or inclination:count:offset (degrees)");
    DirectionRing r;
    r.theta_deg = parse_real(parts[0], option);
    const std::size_t count = parse_count(parts[1], option);
    if (parts.size() == 3) r.offset_deg = parse_real(parts[2], option);
    if (!(r.theta_deg >= 0 && r.theta_deg < 90)) throw InputError(option + " '" + text + "': inclination " + parts[0] + " is not in [0, 90)");
    if (count < 1 || count > 360) throw InputError(option + " '" + text + "': ring '" + item + "' needs 1 to 360 directions");
    if (!rings.empty() && r.theta_deg <= rings.back().theta_deg) throw InputError(option + " '" + text + "': inclinations must ascend");
    r.count = static_cast<std::uint32_t>(count);
    rings.push_back(r);
  }
  if (rings.empty()) throw InputError(option + ": no rings given");
  return rings;
}

bool parse_on_off(const std::string& text, const std::string& option) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw InputError(option + " '" + text + "': use on or off");
}

}  // namespace spax::cli
