// Turning a render into what a viewer sees: XYZ scaled so the scene's white diffuser is Y = 1,
// adapted from the scene white to D65 (Bradford) as an eye or camera white balance would,
// then through the OpenColorIO display transform to 8-bit sRGB; the background is grey 32.
#pragma once
#include <cstdint>
#include <vector>

#include "formats/images/display_transform.hpp"
#include "render/scene/renderer.hpp"

namespace spax::cli {

// The linear map from a render's XYZ to display-referred XYZ: its scene white to D65 (Bradford,
// unless not `adapt`) at Y = 1.
Eigen::Matrix3d display_white_balance(const RenderResult& render, bool adapt = true);
std::vector<std::uint8_t> display_pixels(const RenderResult& render, const DisplayTransform& display, bool adapt = true);

}  // namespace spax::cli
