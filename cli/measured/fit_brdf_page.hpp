// FIT.html of `spax fit-brdf`: measured against fitted in the plane of incidence for several θi
// (three bands, or R G B), and the best fit's relative residual over (θh, θd), as inline SVG.
#pragma once
#include <string>
#include <vector>

#include "fit/measured/brdf_fit.hpp"
#include "formats/measured/brdf_measurement.hpp"

namespace spax::cli {

struct FittedModel {
  std::string name;  // "ward-gm", "blinn-phong", ...
  BrdfFit fit;
};

// `plane`: measured values in the plane of incidence (the file's own points there, or a
// table's lookups); `all`: every point fitted. The first of `fits` is the best.
std::string fit_brdf_page(const BrdfMeasurement& plane, const BrdfMeasurement& all, const BrdfPoints& points, const std::vector<FittedModel>& fits);

}  // namespace spax::cli
