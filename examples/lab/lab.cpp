// lab SPECTRA.csv|.cgats [ILLUMINANT]: CIE 1931 XYZ and L*a*b* of each reflectance in the file
// under the illuminant (default D50), one line per spectrum: CIE 015 sums at 5 nm, 380-780 nm
// (the default grid, as spax color lab).
#include <spax/spax.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: lab SPECTRA [ILLUMINANT]\n");
    return 2;
  }
  try {
    const spax::SpectralTable table = spax::read_spectra(argv[1]);
    const auto weights = spax::TristimulusWeights::for_reflectance(spax::Observer::cie1931(), spax::illuminant_by_name(argc == 3 ? argv[2] : "D50"));
    for (std::size_t i = 0; i < table.size(); ++i) {
      const Eigen::Vector3d xyz = weights.xyz(table.spectrum(i));
      const Eigen::Vector3d lab = spax::xyz_to_lab(xyz, weights.white);
      std::printf("%s %.4f %.4f %.4f %.4f %.4f %.4f\n", table.names[i].c_str(), xyz.x(), xyz.y(), xyz.z(), lab.x(), lab.y(), lab.z());
    }
  } catch (const spax::InputError& e) {
    std::fprintf(stderr, "lab: %s\n", e.what());
    return 2;
  }
  return 0;
}
