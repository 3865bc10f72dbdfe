// XYZ → display sRGB through OpenColorIO: a built-in config (CIE XYZ D65 → linear sRGB → the
// sRGB curve), or the user's $OCIO config when set (its XYZ space → default display and view).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace spax {

class DisplayTransform {
public:
  DisplayTransform();
  ~DisplayTransform();
  // XYZ (D65-referred, Y = 1 white) → 8-bit display RGB, clipped.
  std::vector<std::uint8_t> to_display(const std::vector<Eigen::Vector3f>& xyz) const;
  std::string description() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spax
