// The inputs of the light-dome commands (spax lights, spax fit-images): image lists, number
// rows (light directions, intensities) and one light's image read as linear floats.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fit/light_dome/single_view.hpp"
#include "fit/light_dome/sphere_in_image.hpp"
#include "formats/base/text_lines.hpp"

namespace spax::cli {

// The lines of a list with something on them: blank lines and # comments (whole lines, or from
// a # to the end of the line) left out, each trimmed.
std::vector<detail::NumberedLine> content_lines(const std::string& text);

// One light's image as a list names it: one file, or an exposure bracket on one line
// ("a.png b.png c.png", times from EXIF, or "a.png@0.01 b.png@0.04 …" in seconds).
struct LightSource {
  std::vector<std::filesystem::path> files;  // relative to the list's folder resolved
  std::vector<double> times;                 // empty: from the files' metadata
  std::size_t line = 0;
  std::string name() const;                  // the file, or "first … last" for a bracket
};

// The images a list names, one line each: a whole line naming a file is that file (spaces and
// all); otherwise words separated by spaces or tabs, each FILE or FILE@SECONDS. InputError
// naming the list and line for a time that is not a positive number, or times for only some.
std::vector<LightSource> light_sources(const std::filesystem::path& list);

// One row of numbers per content line (spaces, tabs or commas between); InputError naming the
// file and line for a word that is not a finite number or a row of the wrong length.
std::vector<std::vector<double>> number_rows(const std::filesystem::path& file, std::size_t min_columns, std::size_t max_columns);

// An image as linear floats in [0, 1] of its storage range (floating-point files as stored):
// PNG, spax's 16-bit TIFF frames, or any format OpenImageIO reads. direction is left unset.
LightImage read_light_image(const std::filesystem::path& path);

// One channel of an image.
GreyImage channel_of(const LightImage& image, std::size_t channel);

// A mask's first channel (any format read_light_image reads); InputError naming it unless it is
// width × height, the images'.
GreyImage read_mask(const std::filesystem::path& path, std::size_t width, std::size_t height);

// A source read: its file, or its bracket merged as spax hdr merge does (the default response:
// linear for 16-bit and raw files, Debevec's for 8-bit ones), linear floats with no clip level.
LightImage read_light_source(const LightSource& source);

}  // namespace spax::cli
