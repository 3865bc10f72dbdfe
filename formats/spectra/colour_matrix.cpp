#include "formats/spectra/colour_matrix.hpp"

#include <sstream>

#include "formats/base/atomic_file.hpp"
#include "formats/base/numeric_csv.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"

namespace spax {

void write_colour_matrix(const std::filesystem::path& path, const ColourMatrix& m) {
  // Ten digits: the white as a person reads it (Y = 100, not 99.99999999999999).
  std::string csv = "# white_xyz " + format_number(m.white[0]) + " " + format_number(m.white[1]) + " " + format_number(m.white[2]) + " (" +
                    m.illuminant + ")\nband,X,Y,Z\n";
  for (Eigen::Index b = 0; b < m.matrix.cols(); ++b)
    csv += detail::shortest_number(m.bands[static_cast<std::size_t>(b)]) + "," + detail::shortest_number(m.matrix(0, b)) + "," +
           detail::shortest_number(m.matrix(1, b)) + "," + detail::shortest_number(m.matrix(2, b)) + "\n";
  write_file_atomically(path, csv);
}

ColourMatrix read_colour_matrix(const std::filesystem::path& path) {
  const std::string text = detail::read_text_file(path);
  const NumericTable t = parse_numeric_csv(text, path.string(), 4);
  const std::size_t band = t.column("band", path.string()), x = t.column("X", path.string()), y = t.column("Y", path.string()),
                    z = t.column("Z", path.string());
  ColourMatrix m;
  m.matrix.resize(3, static_cast<Eigen::Index>(t.rows.size()));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    m.bands.push_back(t.rows[r][band]);
    m.matrix.col(static_cast<Eigen::Index>(r)) << t.rows[r][x], t.rows[r][y], t.rows[r][z];
  }
  m.illuminant = "D50";
  m.white = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D50")).white;
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    if (line.rfind("# white_xyz", 0) != 0) continue;
    std::istringstream fields(line.substr(11));
    Eigen::Vector3d w;
    if (!(fields >> w[0] >> w[1] >> w[2]) || !(w.minCoeff() > 0)) throw input_error_at(path.string(), number, "white_xyz needs three positive numbers");
    m.white = w;
    std::string rest;
    std::getline(fields, rest);
    const auto open = rest.find('('), close = rest.find(')');
    m.illuminant = open != std::string::npos && close > open ? rest.substr(open + 1, close - open - 1) : "the file's white";
  }
  return m;
}

}  // namespace spax
