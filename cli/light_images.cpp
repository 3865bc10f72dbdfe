#include "cli/light_images.hpp"

#include <cctype>
#include <cmath>

#include "cli/number_arguments.hpp"
#include "formats/frame_tiff.hpp"
#include "formats/photo_input.hpp"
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

std::vector<std::filesystem::path> image_list(const std::filesystem::path& list) {
  std::vector<std::filesystem::path> files;
  const std::string text = detail::read_text_file(list);
  for (const NumberedLine& l : content_lines(text)) files.push_back(list.parent_path() / std::string(l.text));
  return files;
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

}  // namespace spax::cli
