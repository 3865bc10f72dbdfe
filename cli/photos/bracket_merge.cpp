#include "cli/photos/bracket_merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "formats/images/image_input.hpp"
#include "formats/images/photo_input.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

std::vector<std::vector<std::uint16_t>> planes(const StoredImage& image) {
  std::vector<std::vector<std::uint16_t>> out(image.channels, std::vector<std::uint16_t>(image.width * image.height));
  for (std::size_t p = 0; p < image.width * image.height; ++p)
    for (std::size_t c = 0; c < image.channels; ++c) out[c][p] = image.values[p * image.channels + c];
  return out;
}

// Exposure times from each photograph's metadata (EXIF ExposureTime), scaled by (N₀/N)² and
// ISO/ISO₀ where the aperture or the sensitivity differ from the first image's; `source` says
// what was read. InputError naming the first file without an exposure time.
std::vector<double> exposures_from_metadata(const std::vector<std::string>& files, const std::vector<Photo>& photos, std::string& source) {
  std::vector<double> t;
  bool f_differs = false, iso_differs = false;
  for (std::size_t i = 0; i < photos.size(); ++i) {
    if (!photos[i].exposure_s)
      throw InputError(files[i] + ": no exposure time in its metadata (EXIF ExposureTime" + (photos[i].format == "png" ? "; PNG is read without metadata" : "") +
                       "); give --exposure-times");
    t.push_back(*photos[i].exposure_s);
    f_differs = f_differs || (photos[i].f_number && photos[0].f_number && *photos[i].f_number != *photos[0].f_number);
    iso_differs = iso_differs || (photos[i].iso && photos[0].iso && *photos[i].iso != *photos[0].iso);
  }
  for (std::size_t i = 0; i < photos.size(); ++i) {
    if (f_differs && photos[i].f_number && photos[0].f_number) t[i] *= std::pow(*photos[0].f_number / *photos[i].f_number, 2);
    if (iso_differs && photos[i].iso && photos[0].iso) t[i] *= *photos[i].iso / *photos[0].iso;
  }
  source = "EXIF ExposureTime";
  if (f_differs) source += ", scaled by the aperture (f-number) relative to " + files[0];
  if (iso_differs) source += ", scaled by the ISO relative to " + files[0];
  return t;
}

}  // namespace

BracketMerge merge_bracket(const std::vector<std::string>& given, const std::optional<std::vector<double>>& times_given, std::string method) {
  std::map<std::filesystem::path, std::string> seen;
  for (const std::string& f : given) {
    std::error_code ec;
    const std::filesystem::path key = std::filesystem::weakly_canonical(f, ec);
    if (const auto [it, inserted] = seen.emplace(ec ? std::filesystem::path(f) : key, f); !inserted)
      throw InputError(f + ": given twice (also as " + it->second + "); each exposure is a different image");
  }
  std::vector<Photo> photos;
  for (const std::string& f : given) {
    photos.push_back(read_photo(f));
    if (!photos.back().floating.empty())
      throw InputError(f + ": a floating-point image is high dynamic range already; merge the camera's integer exposures");
    const StoredImage &a = photos.front().image, &b = photos.back().image;
    if (b.width != a.width || b.height != a.height || b.channels != a.channels || b.bits != a.bits)
      throw InputError(f + ": " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " + std::to_string(b.channels) +
                       " channel(s), " + std::to_string(b.bits) + "-bit, but " + given[0] + " is " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + ", " + std::to_string(a.channels) + " channel(s), " + std::to_string(a.bits) + "-bit");
  }
  std::vector<double> given_times;
  std::string time_source;
  if (times_given) {
    given_times = *times_given;
    if (given_times.size() != given.size())
      throw InputError("--exposure-times: " + std::to_string(given_times.size()) + " times for " + std::to_string(given.size()) + " images");
    time_source = "--exposure-times";
  } else {
    given_times = exposures_from_metadata(given, photos, time_source);
  }
  for (std::size_t i = 0; i < given.size(); ++i)
    if (!(given_times[i] > 0)) throw InputError(given[i] + ": exposure time " + format_number(given_times[i]) + " s must be positive");
  // Any order (datasets often list the longest first): sorted by exposure, stably.
  std::vector<std::size_t> order(given_times.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return given_times[a] < given_times[b]; });
  BracketMerge out;
  std::vector<std::string>& files = out.files;
  std::vector<double>& times = out.times;
  std::vector<StoredImage> images;
  for (std::size_t i : order) files.push_back(given[i]), times.push_back(given_times[i]), images.push_back(std::move(photos[i].image));
  // Raw files are linear; 8-bit images are display-encoded (JPEG, most PNGs): recover their curve.
  bool& raw = out.raw;
  for (const Photo& p : photos) raw = raw || p.raw;
  if (method.empty()) method = raw || images[0].bits == 16 ? "linear" : "debevec";

  const std::size_t channels = images[0].channels, levels = images[0].bits == 8 ? 256 : 65536;
  const std::size_t pixels = images[0].width * images[0].height;
  std::vector<std::vector<std::vector<std::uint16_t>>> split;  // [image][channel][pixel]
  for (const StoredImage& image : images) split.push_back(planes(image));

  std::vector<CameraResponse>& curves = out.curves;
  ChannelImage& merged = out.image;
  merged = ChannelImage{images[0].width, images[0].height, {}, std::vector<float>(pixels * channels)};
  merged.channels = channels == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"R", "G", "B"};
  std::size_t& unusable = out.unusable;
  for (std::size_t c = 0; c < channels; ++c) {
    std::vector<ResponseBracket> brackets;
    for (std::size_t i = 0; i < images.size(); ++i) brackets.push_back({split[i][c], times[i]});
    const CameraResponse curve = method == "linear" ? linear_response(levels) : recover_response_debevec(brackets, levels);
    const ResponseMerge m = merge_with_response(brackets, curve);
    if (m.unusable == pixels)
      throw InputError("every pixel of channel " + merged.channels[c] + " is clipped or black in every image (" + files.front() +
                       " … " + files.back() + ")");
    unusable = std::max(unusable, m.unusable);
    for (std::size_t p = 0; p < pixels; ++p) merged.values[p * channels + c] = m.irradiance[p];
    curves.push_back(curve);
  }
  out.method = method, out.time_source = time_source;
  return out;
}

}  // namespace spax::cli
