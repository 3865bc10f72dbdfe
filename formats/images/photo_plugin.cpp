// libspax_photo.so: photographs in every format OpenImageIO reads (JPEG, TIFF, camera raw and
// DNG through libraw, OpenEXR, Radiance HDR, …), as the values the file stores (integers, or
// floats for floating-point files), with the exposure metadata. Loaded by formats/images/photo_input.cpp only when such a file is read.
#include "formats/images/photo_plugin.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace {

int fail(char* error, std::size_t size, const std::string& message) {
  std::snprintf(error, size, "%s", message.c_str());
  return 1;
}

double attribute(const OIIO::ImageSpec& spec, const char* name) {
  const OIIO::ParamValue* p = spec.find_attribute(name);
  if (!p) return std::numeric_limits<double>::quiet_NaN();
  const double v = p->get_float();
  return std::isfinite(v) && v > 0 ? v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

extern "C" int spax_photo_version(void) { return SPAX_PHOTO_PLUGIN_VERSION; }

extern "C" int spax_photo_read(const char* path, SpaxPhoto* out, char* error, std::size_t error_size) {
  *out = SpaxPhoto{};
  OIIO::ImageSpec config;
  // Camera raw: demosaiced in the camera's own primaries, linear, 16-bit, no automatic brightening,
  // so the values stay proportional to the exposure.
  config.attribute("raw:ColorSpace", "raw");
  config.attribute("raw:auto_bright", 0);
  config.attribute("raw:use_camera_wb", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) return fail(error, error_size, "cannot read as a photograph: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int colour = spec.nchannels - (spec.alpha_channel >= 0 ? 1 : 0);
  if (colour != 1 && colour != 3) return fail(error, error_size, std::to_string(spec.nchannels) + " channels; spax reads grey or RGB photographs");
  const OIIO::TypeDesc stored = spec.format;
  const bool floating = stored.is_floating_point();
  if (!floating && stored != OIIO::TypeDesc::UINT8 && stored != OIIO::TypeDesc::UINT16)
    return fail(error, error_size, std::string("stores ") + stored.c_str() + " values; spax reads 8- or 16-bit integer or floating-point photographs");
  if (spec.width <= 0 || spec.height <= 0 || static_cast<double>(spec.width) * spec.height > 1e9)
    return fail(error, error_size, "has an unusable size " + std::to_string(spec.width) + "x" + std::to_string(spec.height));
  const std::size_t n = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(colour);
  void* buffer = std::malloc(n * (floating ? sizeof(float) : sizeof(std::uint16_t)));
  if (!buffer) return fail(error, error_size, "out of memory");
  bool ok;
  if (floating) {
    ok = in->read_image(0, 0, 0, colour, OIIO::TypeDesc::FLOAT, buffer);
  } else if (stored == OIIO::TypeDesc::UINT8) {  // widened to 16 bits, values kept 0..255
    std::string bytes(n, '\0');
    ok = in->read_image(0, 0, 0, colour, OIIO::TypeDesc::UINT8, bytes.data());
    for (std::size_t i = 0; ok && i < n; ++i) static_cast<std::uint16_t*>(buffer)[i] = static_cast<unsigned char>(bytes[i]);
  } else {
    ok = in->read_image(0, 0, 0, colour, OIIO::TypeDesc::UINT16, buffer);
  }
  // A truncated JPEG reads "successfully" with grey filled in and only a warning: any message
  // from the reader is a failure here.
  const std::string complaint = in->geterror();
  if (!ok || !complaint.empty()) {
    std::free(buffer);
    return fail(error, error_size, "cannot read its pixels: " + (complaint.empty() ? std::string("unknown error") : complaint));
  }
  out->width = static_cast<std::uint32_t>(spec.width), out->height = static_cast<std::uint32_t>(spec.height);
  out->channels = static_cast<std::uint32_t>(colour);
  out->bits = floating ? 32 : stored == OIIO::TypeDesc::UINT8 ? 8 : 16;
  if (floating) out->floats = static_cast<float*>(buffer);
  else out->values = static_cast<std::uint16_t*>(buffer);
  out->exposure_s = attribute(spec, "ExposureTime");
  out->f_number = attribute(spec, "FNumber");
  out->iso = attribute(spec, "Exif:PhotographicSensitivity");
  if (std::isnan(out->iso)) out->iso = attribute(spec, "Exif:ISOSpeedRatings");
  out->raw = std::strcmp(in->format_name(), "raw") == 0;
  std::snprintf(out->format, sizeof out->format, "%s", in->format_name());
  in->close();
  return 0;
}

extern "C" void spax_photo_free(SpaxPhoto* photo) {
  std::free(photo->values);
  std::free(photo->floats);
  photo->values = nullptr, photo->floats = nullptr;
}
