#include "formats/images/display_transform.hpp"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "spectral/error.hpp"
#include "spectral/rgb_space.hpp"

namespace OCIO = OCIO_NAMESPACE;

namespace spax {

struct DisplayTransform::Impl {
  OCIO::ConstCPUProcessorRcPtr cpu;
  std::string description;
};

namespace {

OCIO::ConstConfigRcPtr builtin_config() {
  OCIO::ConfigRcPtr config = OCIO::Config::CreateRaw()->createEditableCopy();
  auto linear = OCIO::ColorSpace::Create();
  linear->setName("lin_srgb");
  config->addColorSpace(linear);

  const Eigen::Matrix3d m = RgbSpace::by_name("srgb").from_xyz;
  double m44[16] = {m(0, 0), m(0, 1), m(0, 2), 0, m(1, 0), m(1, 1), m(1, 2), 0, m(2, 0), m(2, 1), m(2, 2), 0, 0, 0, 0, 1};
  auto to_linear = OCIO::MatrixTransform::Create();
  to_linear->setMatrix(m44);
  auto xyz = OCIO::ColorSpace::Create();
  xyz->setName("CIE-XYZ-D65");
  xyz->setTransform(to_linear, OCIO::COLORSPACE_DIR_TO_REFERENCE);
  config->addColorSpace(xyz);

  // IEC 61966-2-1: the ExponentWithLinear transform decodes; its inverse encodes.
  auto curve = OCIO::ExponentWithLinearTransform::Create();
  const double gamma[4] = {2.4, 2.4, 2.4, 1.0}, offset[4] = {0.055, 0.055, 0.055, 0.0};
  curve->setGamma(gamma);
  curve->setOffset(offset);
  curve->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
  auto srgb = OCIO::ColorSpace::Create();
  srgb->setName("sRGB");
  srgb->setTransform(curve, OCIO::COLORSPACE_DIR_FROM_REFERENCE);
  config->addColorSpace(srgb);
  return config;
}

}  // namespace

DisplayTransform::DisplayTransform() : impl_(std::make_unique<Impl>()) {
  try {
    if (const char* env = std::getenv("OCIO"); env && *env) {
      OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromEnv();
      std::string source;
      for (int i = 0; i < config->getNumColorSpaces(); ++i) {
        const std::string name = config->getColorSpaceNameByIndex(i);
        if (name.find("XYZ") != std::string::npos) {
          source = name;
          break;
        }
      }
      if (source.empty()) throw InputError(std::string("$OCIO config ") + env + " has no colour space with XYZ in its name");
      const char* display = config->getDefaultDisplay();
      const char* view = config->getDefaultView(display);
      auto transform = OCIO::DisplayViewTransform::Create();
      transform->setSrc(source.c_str());
      transform->setDisplay(display);
      transform->setView(view);
      impl_->cpu = config->getProcessor(transform)->getDefaultCPUProcessor();
      impl_->description = std::string("$OCIO ") + env + ": " + source + " → " + display + " / " + view;
    } else {
      impl_->cpu = builtin_config()->getProcessor("CIE-XYZ-D65", "sRGB")->getDefaultCPUProcessor();
      impl_->description = "built-in OpenColorIO config: CIE-XYZ-D65 → sRGB";
    }
  } catch (const OCIO::Exception& e) {
    throw InputError(std::string("OpenColorIO: ") + e.what());
  }
}

DisplayTransform::~DisplayTransform() = default;

std::string DisplayTransform::description() const { return impl_->description; }

std::vector<std::uint8_t> DisplayTransform::to_display(const std::vector<Eigen::Vector3f>& xyz) const {
  std::vector<float> buffer(xyz.size() * 3);
  for (std::size_t i = 0; i < xyz.size(); ++i)
    for (int c = 0; c < 3; ++c) buffer[3 * i + c] = std::max(0.f, xyz[i][c]);
  OCIO::PackedImageDesc desc(buffer.data(), static_cast<long>(xyz.size()), 1, 3);
  impl_->cpu->apply(desc);
  std::vector<std::uint8_t> out(buffer.size());
  for (std::size_t i = 0; i < buffer.size(); ++i)
    out[i] = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(std::isfinite(buffer[i]) ? buffer[i] : 0.f, 0.f, 1.f)));
  return out;
}

}  // namespace spax
