#include "spectral/rgb_space.hpp"

#include <Eigen/LU>
#include <cctype>
#include <cmath>

#include "spectral/color_spaces.hpp"
#include "spectral/error.hpp"

namespace spax {

RgbSpace RgbSpace::from_primaries(std::string name, Eigen::Vector2d red, Eigen::Vector2d green, Eigen::Vector2d blue,
                                  Eigen::Vector2d white, TransferFunction transfer) {
  Eigen::Matrix3d primaries;
  primaries.col(0) = xy_to_xyz(red);
  primaries.col(1) = xy_to_xyz(green);
  primaries.col(2) = xy_to_xyz(blue);
  // Scale each primary so that they add up to the white (SMPTE RP 177 normalised primary matrix).
  const Eigen::Vector3d scale = primaries.inverse() * xy_to_xyz(white);
  RgbSpace space{std::move(name), red, green, blue, white, transfer, primaries * scale.asDiagonal(), {}};
  space.from_xyz = space.to_xyz.inverse();
  return space;
}

static std::vector<RgbSpace> build_spaces() {
  using V = Eigen::Vector2d;
  const V d65(0.3127, 0.3290), aces(0.32168, 0.33767), e(1.0 / 3.0, 1.0 / 3.0);
  return {
      // IEC 61966-2-1 (sRGB) = ITU-R BT.709 primaries.
      RgbSpace::from_primaries("srgb", V(0.64, 0.33), V(0.30, 0.60), V(0.15, 0.06), d65, TransferFunction::Srgb),
      // SMPTE EG 432-1 P3 primaries with D65 and the sRGB transfer function (Apple Display P3).
      RgbSpace::from_primaries("display-p3", V(0.680, 0.320), V(0.265, 0.690), V(0.150, 0.060), d65, TransferFunction::Srgb),
      // ITU-R BT.2020.
      RgbSpace::from_primaries("rec2020", V(0.708, 0.292), V(0.170, 0.797), V(0.131, 0.046), d65, TransferFunction::Rec2020),
      // ACES AP1 (ACEScg, Academy S-2014-004) and AP0 (ACES2065-1, SMPTE ST 2065-1).
      RgbSpace::from_primaries("acescg", V(0.713, 0.293), V(0.165, 0.830), V(0.128, 0.044), aces, TransferFunction::Linear),
      RgbSpace::from_primaries("aces2065-1", V(0.7347, 0.2653), V(0.0, 1.0), V(0.0001, -0.0770), aces, TransferFunction::Linear),
      // Sharp RGB of Ward & Eydelberg-Vileshin (EGWR 2002), from the sharpened-sensor matrix of
      // Süsstrunk, Holm & Finlayson (2000), with white E; linear.
      RgbSpace::from_primaries("sharp", V(0.6898, 0.3206), V(0.0736, 0.9003), V(0.1166, 0.0374), e, TransferFunction::Linear),
  };
}

static const std::vector<RgbSpace>& spaces() {
  static const std::vector<RgbSpace> list = build_spaces();
  return list;
}

std::vector<std::string> RgbSpace::names() {
  std::vector<std::string> out;
  for (const auto& s : spaces()) out.push_back(s.name);
  return out;
}

const RgbSpace& RgbSpace::by_name(std::string_view requested) {
  std::string name(requested);
  for (char& c : name) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name == "p3") name = "display-p3";
  if (name == "aces") name = "aces2065-1";
  for (const auto& s : spaces())
    if (s.name == name) return s;
  std::string known;
  for (const auto& s : spaces()) known += (known.empty() ? "" : ", ") + s.name;
  throw InputError("unknown RGB space '" + std::string(requested) + "' (known: " + known + ")");
}

double RgbSpace::encode(double v) const {
  switch (transfer) {
    case TransferFunction::Srgb:
      return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    case TransferFunction::Rec2020: {
      constexpr double alpha = 1.09929682680944, beta = 0.018053968510807;
      return v < beta ? 4.5 * v : alpha * std::pow(v, 0.45) - (alpha - 1.0);
    }
    case TransferFunction::Linear:
      break;
  }
  return v;
}

double RgbSpace::decode(double v) const {
  switch (transfer) {
    case TransferFunction::Srgb:
      return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    case TransferFunction::Rec2020: {
      constexpr double alpha = 1.09929682680944, beta = 0.018053968510807;
      return v < 4.5 * beta ? v / 4.5 : std::pow((v + alpha - 1.0) / alpha, 1.0 / 0.45);
    }
    case TransferFunction::Linear:
      break;
  }
  return v;
}

}  // namespace spax
