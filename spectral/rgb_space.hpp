// RGB colour spaces built from primaries and a white (the normalised primary matrix), with
// their transfer functions: sRGB, Display P3, Rec.2020, ACEScg, ACES2065-1 and "sharp" RGB.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace spax {

enum class TransferFunction { Linear, Srgb, Rec2020 };

struct RgbSpace {
  std::string name;
  Eigen::Vector2d red, green, blue, white;  // CIE 1931 xy
  TransferFunction transfer = TransferFunction::Linear;
  Eigen::Matrix3d to_xyz;    // linear RGB → XYZ, with RGB (1,1,1) → the white at Y = 1
  Eigen::Matrix3d from_xyz;  // its inverse

  static RgbSpace from_primaries(std::string name, Eigen::Vector2d red, Eigen::Vector2d green, Eigen::Vector2d blue,
                                 Eigen::Vector2d white, TransferFunction transfer);

  // srgb, display-p3, rec2020, acescg, aces2065-1, sharp (case-insensitive; "-" and "_" alike).
  // Throws InputError naming the known spaces.
  static const RgbSpace& by_name(std::string_view name);
  static std::vector<std::string> names();

  // Linear → encoded (display-referred) value, and back; identity for linear spaces.
  double encode(double linear) const;
  double decode(double encoded) const;
};

}  // namespace spax
