// The colour matrix of `spax color calibrate -o M.csv`: camera band (or RGB) values → CIE XYZ,
// one row per band (`band,X,Y,Z`), and a comment naming the white it was fitted under:
//   # white_xyz 96.42 100 82.51 (D50)
// so a reader can adapt the XYZ it gives (e.g. to D65 for sRGB). Read back by spax hdr merge.
#pragma once
#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

namespace spax {

struct ColourMatrix {
  std::vector<double> bands;  // each row's band (centre nm, or 1, 2, 3)
  Eigen::MatrixXd matrix;     // 3 × bands: XYZ = matrix · values
  Eigen::Vector3d white;      // XYZ of the perfect white it was fitted under (Y = 100)
  std::string illuminant;     // its name, for messages and headers
};

void write_colour_matrix(const std::filesystem::path& path, const ColourMatrix& m);
// InputError naming the file and line for anything else; a file without the white comment is
// taken as fitted under D50 (spax color calibrate's default).
ColourMatrix read_colour_matrix(const std::filesystem::path& path);

}  // namespace spax
