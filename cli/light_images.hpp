// The inputs of the light-dome commands (spax lights, spax fit-images): image lists, number
// rows (light directions, intensities) and one light's image read as linear floats.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fit/single_view.hpp"
#include "formats/text_lines.hpp"

namespace spax::cli {

// The lines of a list with something on them: blank lines and # comments (whole lines, or from
// a # to the end of the line) left out, each trimmed.
std::vector<detail::NumberedLine> content_lines(const std::string& text);

// The images a list names, one per line, relative to the list.
std::vector<std::filesystem::path> image_list(const std::filesystem::path& list);

// One row of numbers per content line (spaces, tabs or commas between); InputError naming the
// file and line for a word that is not a finite number or a row of the wrong length.
std::vector<std::vector<double>> number_rows(const std::filesystem::path& file, std::size_t min_columns, std::size_t max_columns);

// An image as linear floats in [0, 1] of its storage range (floating-point files as stored):
// PNG, spax's 16-bit TIFF frames, or any format OpenImageIO reads. direction is left unset.
LightImage read_light_image(const std::filesystem::path& path);

}  // namespace spax::cli
