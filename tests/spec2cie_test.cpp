// Agreement with an independent implementation: ArgyllCMS spec2cie (Debian `argyll`) on the
// CIE test colour samples of Debian `colord-data`.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "formats/spectra/cgats.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/illuminant.hpp"
#include "test_support.hpp"

using namespace spax;

// spec2cie integrates at 1 nm over 360..830 nm with linear interpolation of the 5 nm data; on that
// grid spax agrees to a mean ΔE76 of 1.1e-3 (A), 0.011 (D50), 4e-5 (D65), 2.5e-4 (F8). On spax's default 5 nm grid the
// difference is the integration method itself (mean 0.04..0.07 here), not an error.
TEST_CASE("L*a*b* of the CIE test colour samples agree with ArgyllCMS spec2cie (mean ΔE76 < 0.02)") {
  const std::filesystem::path tcs = "/usr/share/colord/ref/CIE-TCS.sp";
  REQUIRE(std::filesystem::exists(tcs));  // scripts/setup installs colord-data
  REQUIRE(std::system("command -v spec2cie >/dev/null") == 0);  // and argyll
  test::TempDir dir;
  const SpectralTable samples = read_spectra(tcs);
  REQUIRE(samples.size() == 15);
  // Argyll needs MEAS_TYPE, which colord's file lacks: spax's own CGATS writer adds it, so
  // this also checks that Argyll reads what spax writes.
  const std::filesystem::path input = dir / "tcs.sp";
  write_spectra(input, samples);
  for (const char* name : {"A", "D50", "D65", "F8"}) {
    INFO(name);
    const std::filesystem::path out = dir / (std::string(name) + ".sp");
    const std::string command = std::string("spec2cie -i ") + name + " " + input.string() + " " + out.string() + " >/dev/null 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
    const auto tables = parse_cgats(test::read_text(out), out.string());
    const CgatsTable& t = tables.at(0);
    // <illuminant>LAB (ALAB, D65LAB, F8LAB) is L*a*b* relative to the illuminant's white; Argyll's
    // LAB is relative to D50, and it leaves the other out under D50, where the two are the same.
    const std::string prefix = t.field_index(std::string(name) + "LAB_L") >= 0 ? std::string(name) + "LAB_" : "LAB_";
    const int L = t.field_index(prefix + "L"), a = t.field_index(prefix + "A"), b = t.field_index(prefix + "B");
    REQUIRE((L >= 0 && a >= 0 && b >= 0));
    REQUIRE(t.rows.size() == samples.size());

    const auto weights = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name(name),
                                                             WavelengthGrid::range(360, 830, 1));
    double sum = 0, worst = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d ours = xyz_to_lab(weights.xyz(samples.spectrum(i)), weights.white);
      const Eigen::Vector3d argyll(std::stod(t.rows[i][L]), std::stod(t.rows[i][a]), std::stod(t.rows[i][b]));
      const double d = delta_e_76(ours, argyll);
      sum += d;
      worst = std::max(worst, d);
    }
    const double mean = sum / samples.size();
    INFO("mean ΔE76 " << mean << ", max " << worst);
    CHECK(mean < 0.02);
    CHECK(worst < 0.05);
  }
}
