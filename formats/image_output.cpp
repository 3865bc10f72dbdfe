#include "formats/image_output.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "spectral/error.hpp"

namespace spax {
namespace {

// A temporary file beside `path` that keeps its extension, so OpenImageIO picks the format.
std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  std::string name = (path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path()).string() + "/." +
                     path.stem().string() + ".tmp-XXXXXX" + ext;
  const int fd = mkstemps(name.data(), static_cast<int>(ext.size()));
  if (fd < 0) throw InputError(path.string() + ": cannot create a file there");
  ::close(fd);
  return name;
}

void write_image(const std::filesystem::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
  const std::filesystem::path tmp = temporary_beside(path);
  auto out = OIIO::ImageOutput::create(tmp.string());
  bool ok = out && out->open(tmp.string(), spec) && out->write_image(type, data) && out->close();
  const std::string why = out ? out->geterror() : OIIO::geterror();
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path.string() + ": cannot write image" + (why.empty() ? "" : ": " + why));
  }
}

}  // namespace

void write_png(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != width * height * 3) throw std::invalid_argument("write_png: buffer size");
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  write_image(path, spec, OIIO::TypeDesc::UINT8, rgb.data());
}

void write_exr(const std::filesystem::path& path, std::size_t width, std::size_t height,
               const std::vector<std::string>& channels, const std::vector<float>& pixels) {
  if (pixels.size() != width * height * channels.size()) throw std::invalid_argument("write_exr: buffer size");
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), static_cast<int>(channels.size()),
                       OIIO::TypeDesc::FLOAT);
  spec.channelnames = channels;
  spec.attribute("compression", "zip");
  write_image(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

}  // namespace spax
