#include "cli/photos/light_images.hpp"

#include <cctype>
#include <cmath>

#include "cli/photos/bracket_merge.hpp"
#include "cli/number_arguments.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/images/photo_input.hpp"
#include "spectral/error.hpp"

namespace spax::cli {

using detail::NumberedLine;
using detail::split_lines;
using detail::trim;

std::vector<NumberedLine> content_lines(const std::string& text) {
  std::vector<NumberedLine> out;
  for (const NumberedLine& l : split_lines(text)) {
    std::string_view t = l.text;
    if (const std::size_t hash = t.find('#'); hash != std::string_view::npos) t = t.substr(0, hash);
    t = trim(t);
    if (!t.empty()) out.push_back({l.number, t});
  }
  return out;
}

std::string LightSource::name() const {
  return files.size() == 1 ? files[0].string() : files.front().string() + " … " + files.back().filename().string();
}

std::vector<LightSource> light_sources(const std::filesystem::path& list) {
  std::vector<LightSource> out;
  const std::string text = detail::read_text_file(list);
  for (const NumberedLine& l : content_lines(text)) {
    LightSource source;
    source.line = l.number;
    const std::filesystem::path whole = list.parent_path() / std::string(l.text);
    std::error_code ec;
    if (std::filesystem::is_regular_file(whole, ec)) {
      source.files.push_back(whole);
      out.push_back(std::move(source));
      continue;
    }
    std::size_t i = 0, with_times = 0;
    const std::string_view s = l.text;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
      if (j == i) break;
      std::string_view word = s.substr(i, j - i);
      if (const std::size_t at = word.rfind('@'); at != std::string_view::npos) {
        double t;
        if (!detail::parse_finite(word.substr(at + 1), t) || !(t > 0))
          throw input_error_at(list.string(), l.number, "'" + std::string(word.substr(at + 1)) + "' is not an exposure time in seconds (FILE@SECONDS)");
        source.times.push_back(t), ++with_times, word = word.substr(0, at);
      }
      source.files.push_back(list.parent_path() / std::string(word));
      i = j;
    }
    if (with_times != 0 && with_times != source.files.size())
      throw input_error_at(list.string(), l.number, "give every exposure of the bracket its time (FILE@SECONDS), or none (read from EXIF)");
    out.push_back(std::move(source));
  }
  return out;
}

std::vector<std::vector<double>> number_rows(const std::filesystem::path& file, std::size_t min_columns, std::size_t max_columns) {
  const std::string text = detail::read_text_file(file);
  std::vector<std::vector<double>> rows;
  for (const NumberedLine& l : content_lines(text)) {
    std::vector<double> row;
    std::size_t i = 0;
    const std::string_view s = l.text;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == ',')) ++i;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != ',') ++j;
      if (j == i) break;
      double v;
      if (!detail::parse_finite(s.substr(i, j - i), v))
        throw input_error_at(file.string(), l.number, "'" + std::string(s.substr(i, j - i)) + "' is not a finite number");
      row.push_back(v), i = j;
    }
    if (row.size() < min_columns || row.size() > max_columns)
      throw input_error_at(file.string(), l.number, std::to_string(row.size()) + " numbers; expected " + std::to_string(min_columns) +
                                                       (max_columns > min_columns ? " or " + std::to_string(max_columns) : std::string()));
    rows.push_back(std::move(row));
  }
  return rows;
}

LightImage read_light_image(const std::filesystem::path& path) {
  LightImage im;
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".tif" || ext == ".tiff") {
    const Frame16 f = read_frame(path, 0);
    im.width = f.width, im.height = f.height, im.channels = 1;
    for (std::uint16_t v : f.pixels) im.values.push_back(static_cast<float>(v) / 65535.0f);
  } else {  // PNG, and every format OpenImageIO reads (JPEG, raw, DNG, EXR, HDR, …)
    Photo photo = read_photo(path);
    const StoredImage& s = photo.image;
    im.width = s.width, im.height = s.height, im.channels = s.channels;
    if (!photo.floating.empty()) {
      im.values = std::move(photo.floating);  // already linear
      im.clip_level = INFINITY;
    } else {
      const float scale = s.bits == 16 ? 65535.0f : 255.0f;
      for (std::uint16_t v : s.values) im.values.push_back(static_cast<float>(v) / scale);
    }
  }
  return im;
}

GreyImage channel_of(const LightImage& image, std::size_t channel) {
  GreyImage g{image.width, image.height, std::vector<float>(image.width * image.height)};
  for (std::size_t p = 0; p < g.values.size(); ++p) g.values[p] = image.values[p * image.channels + channel];
  return g;
}

GreyImage read_mask(const std::filesystem::path& path, std::size_t width, std::size_t height) {
  const LightImage m = read_light_image(path);
  if (m.width != width || m.height != height)
    throw InputError(path.string() + ": the mask is " + std::to_string(m.width) + "x" + std::to_string(m.height) + ", the images " +
                     std::to_string(width) + "x" + std::to_string(height));
  return channel_of(m, 0);
}

LightImage read_light_source(const LightSource& source) {
  if (source.files.size() == 1) return read_light_image(source.files[0]);
  std::vector<std::string> names;
  for (const std::filesystem::path& f : source.files) names.push_back(f.string());
  std::optional<std::vector<double>> times;
  if (!source.times.empty()) times = source.times;
  BracketMerge m = merge_bracket(names, times, "");
  LightImage im;
  im.width = m.image.width, im.height = m.image.height, im.channels = m.image.channels.size();
  im.values = std::move(m.image.values), im.clip_level = INFINITY;
  return im;
}

}  // namespace spax::cli
