#include "formats/material/spectral_exr.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "formats/base/atomic_file.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

// "560,000000" with a comma as the decimal separator, as the layout specifies.
std::string comma_number(double nm) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", nm);
  std::string s = buffer;
  std::replace(s.begin(), s.end(), '.', ',');
  return s;
}

void write_channels(const std::filesystem::path& path, std::size_t width, std::size_t height,
                    const std::vector<std::pair<std::string, const float*>>& channels, std::size_t stride_floats, bool half,
                    const std::vector<std::pair<std::string, std::string>>& attributes, ExrCompression compression) {
  AtomicOutput out(path);
  try {
    Imf::Header header(static_cast<int>(width), static_cast<int>(height));
    header.compression() = compression == ExrCompression::Piz ? Imf::PIZ_COMPRESSION : Imf::ZIP_COMPRESSION;
    for (const auto& [k, v] : attributes) header.insert(k, Imf::StringAttribute(v));
    // OpenEXR converts float slices to half channels on write.
    Imf::FrameBuffer frame;
    const std::size_t stride = stride_floats * sizeof(float);
    for (const auto& [name, first] : channels) {
      header.channels().insert(name, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
      frame.insert(name, Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(first)), stride, stride * width));
    }
    Imf::OutputFile file(out.temporary().c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(static_cast<int>(height));
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": writing the EXR failed: " + e.what());
  }
  out.commit();
}

}  // namespace

double spectral_channel_wavelength(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  std::string rest = name.substr(prefix.size());
  double scale_to_nm = 1;
  bool frequency = false;
  if (rest.ends_with("nm")) rest.resize(rest.size() - 2);
  else if (rest.ends_with("Hz")) rest.resize(rest.size() - 2), frequency = true;
  else if (rest.ends_with("m")) rest.resize(rest.size() - 1), scale_to_nm = 1e9;
  else return -1;
  std::replace(rest.begin(), rest.end(), ',', '.');
  double v = 0;
  auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
  if (ec != std::errc() || ptr != rest.data() + rest.size() || !(v > 0) || !std::isfinite(v)) return -1;
  return frequency ? 299792458.0 / v * 1e9 : v * scale_to_nm;
}

void write_spectral_exr(const std::filesystem::path& path, const SpectralImage& image, bool half, ExrCompression compression) {
  const std::size_t bands = image.wavelengths.size();
  if (image.values.size() != image.width * image.height * bands) throw std::invalid_argument("write_spectral_exr: buffer size");
  std::vector<std::pair<std::string, const float*>> channels;
  const std::string prefix = image.emissive ? "S0." : "T.";
  for (std::size_t k = 0; k < bands; ++k) channels.emplace_back(prefix + comma_number(image.wavelengths[k]) + "nm", image.values.data() + k);
  std::vector<std::pair<std::string, std::string>> attributes = {{"spectralLayoutVersion", "1.0"}};
  if (image.emissive) attributes.emplace_back("emissiveUnits", "W.m^-2.sr^-1");
  // The preview channels share the spectral stride through one interleaved buffer.
  const bool preview = image.preview_rgb.size() == image.width * image.height * 3;
  std::vector<float> all;
  std::size_t stride = bands;
  if (preview) {
    stride = bands + 3;
    all.resize(image.width * image.height * stride);
    for (std::size_t t = 0; t < image.width * image.height; ++t) {
      std::copy_n(&image.values[t * bands], bands, &all[t * stride]);
      std::copy_n(&image.preview_rgb[t * 3], 3, &all[t * stride + bands]);
    }
    for (std::size_t k = 0; k < bands; ++k) channels[k].second = all.data() + k;
    channels.emplace_back("R", all.data() + bands);
    channels.emplace_back("G", all.data() + bands + 1);
    channels.emplace_back("B", all.data() + bands + 2);
  }
  write_channels(path, image.width, image.height, channels, stride, half, attributes, compression);
}

static void read_into(const std::filesystem::path& path, Imf::InputFile& file, const std::vector<std::string>& names, std::vector<float>& out,
                      std::size_t& width, std::size_t& height) {
  const Imath::Box2i dw = file.header().dataWindow();
  const long w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  if (w <= 0 || h <= 0 || w > 65536 || h > 65536) throw InputError(path.string() + ": implausible data window");
  width = static_cast<std::size_t>(w), height = static_cast<std::size_t>(h);
  const std::size_t stride = names.size();
  out.assign(width * height * stride, 0.f);
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < stride; ++c) {
    // Slices are addressed from the data window's origin.
    char* base = reinterpret_cast<char*>(out.data() + c) - (static_cast<long>(dw.min.x) + static_cast<long>(dw.min.y) * w) *
                                                              static_cast<long>(stride * sizeof(float));
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, stride * sizeof(float), stride * sizeof(float) * width));
  }
  file.setFrameBuffer(frame);
  file.readPixels(dw.min.y, dw.max.y);
}

SpectralImage read_spectral_exr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    SpectralImage image;
    std::vector<std::pair<double, std::string>> spectral;
    bool has_rgb = true;
    for (const char* c : {"R", "G", "B"}) has_rgb = has_rgb && file.header().channels().findChannel(c);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      const std::string name = it.name();
      for (const char* prefix : {"T.", "S0."}) {
        const double nm = spectral_channel_wavelength(name, prefix);
        if (nm > 0) {
          if (!spectral.empty() && (std::string(prefix) == "S0.") != image.emissive)
            throw InputError(path.string() + ": mixes reflective (T.) and emissive (S0.) channels");
          image.emissive = std::string(prefix) == "S0.";
          spectral.emplace_back(nm, name);
        }
      }
    }
    if (spectral.empty()) throw InputError(path.string() + ": no spectral channels (T.<λ>nm or S0.<λ>nm)");
    std::sort(spectral.begin(), spectral.end());
    for (std::size_t k = 1; k < spectral.size(); ++k)
      if (spectral[k].first == spectral[k - 1].first)
        throw InputError(path.string() + ": channels " + spectral[k - 1].second + " and " + spectral[k].second + " name the same wavelength");
    std::vector<std::string> names;
    for (const auto& [nm, name] : spectral) image.wavelengths.push_back(nm), names.push_back(name);
    if (has_rgb) names.insert(names.end(), {"R", "G", "B"});
    std::vector<float> all;
    read_into(path, file, names, all, image.width, image.height);
    const std::size_t bands = spectral.size(), stride = names.size(), n = image.width * image.height;
    image.values.resize(n * bands);
    for (std::size_t t = 0; t < n; ++t) std::copy_n(&all[t * stride], bands, &image.values[t * bands]);
    if (has_rgb) {
      image.preview_rgb.resize(n * 3);
      for (std::size_t t = 0; t < n; ++t) std::copy_n(&all[t * stride + bands], 3, &image.preview_rgb[t * 3]);
    }
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": cannot read as OpenEXR: " + e.what());
  }
}

void write_channel_exr(const std::filesystem::path& path, const ChannelImage& image, bool half, ExrCompression compression) {
  if (image.values.size() != image.width * image.height * image.channels.size()) throw std::invalid_argument("write_channel_exr: buffer size");
  std::vector<std::pair<std::string, const float*>> channels;
  for (std::size_t c = 0; c < image.channels.size(); ++c) channels.emplace_back(image.channels[c], image.values.data() + c);
  write_channels(path, image.width, image.height, channels, image.channels.size(), half, image.attributes, compression);
}

ChannelImage read_channel_exr(const std::filesystem::path& path, const std::vector<std::string>& channels) {
  try {
    Imf::InputFile file(path.c_str());
    for (const auto& c : channels)
      if (!file.header().channels().findChannel(c)) throw InputError(path.string() + ": no channel '" + c + "'");
    ChannelImage image;
    image.channels = channels;
    for (auto it = file.header().begin(); it != file.header().end(); ++it)
      if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) image.attributes.emplace_back(it.name(), a->value());
    read_into(path, file, channels, image.values, image.width, image.height);
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": cannot read as OpenEXR: " + e.what());
  }
}

}  // namespace spax
