// Spectral OpenEXR in the layout of Fichet, Pacanowski & Wilkie (JCGT 10(3), 2021): reflective
// channels T.<λ>nm or emissive S0.<λ>nm (comma decimal), with R, G, B preview channels, and
// plain float-channel EXR images for the other maps.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace spax {

struct SpectralImage {
  std::size_t width = 0, height = 0;
  std::vector<double> wavelengths;  // nm, increasing
  std::vector<float> values;        // texel-major: (y * width + x) * bands + band
  std::vector<float> preview_rgb;   // linear sRGB, 3 per texel, optional
  bool emissive = false;            // S0 (radiance) or T (reflectance)
};

enum class ExrCompression { Zip, Piz };

// `half` stores the spectral and preview channels as 16-bit floats.
void write_spectral_exr(const std::filesystem::path& path, const SpectralImage& image, bool half = false,
                        ExrCompression compression = ExrCompression::Zip);

// Reads T.* or S0.* channels whatever number format the writer used ("560,000000nm",
// "560,0nm", "5,6e-07m", "5.35e14Hz"), sorted by wavelength; R, G, B when present.
SpectralImage read_spectral_exr(const std::filesystem::path& path);

// The wavelength in nm that a spectral channel name denotes (e.g. "T.560,5nm" → 560.5),
// or a negative value when the name is not a spectral channel of that prefix.
double spectral_channel_wavelength(const std::string& name, const std::string& prefix);

// Named float channels, interleaved per texel in the given order.
struct ChannelImage {
  std::size_t width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> values;
  std::vector<std::pair<std::string, std::string>> attributes = {};  // string header attributes (e.g. "spax:pitch_mm")
};
void write_channel_exr(const std::filesystem::path& path, const ChannelImage& image, bool half = false,
                       ExrCompression compression = ExrCompression::Zip);
// Reads exactly the named channels (InputError if one is missing) and every string attribute.
ChannelImage read_channel_exr(const std::filesystem::path& path, const std::vector<std::string>& channels);

}  // namespace spax
