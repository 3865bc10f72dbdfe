// relight MATERIAL.spax ILLUMINANT OUT.exr: the material seen from above, lit from 45° by the
// named CIE illuminant (D65, A, F11, LED-B3, ...), rendered spectrally; OUT.exr holds CIE XYZ.
#include <spax/spax.hpp>

#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: relight MATERIAL.spax ILLUMINANT OUT.exr\n");
    return 2;
  }
  try {
    const spax::Material material = spax::read_spax(argv[1]);
    spax::Light light;
    light.spd = spax::illuminant_by_name(argv[2]);
    light.direction = spax::Vec3(std::sin(M_PI / 4), 0, std::cos(M_PI / 4));
    spax::Camera camera;  // orthographic, from above, 256 x 256
    const spax::RenderResult image = spax::render(material, camera, {light});

    spax::ChannelImage exr{image.width, image.height, {"X", "Y", "Z"}, {}};
    double mean_y = 0;
    for (const Eigen::Vector3f& p : image.xyz) {
      exr.values.insert(exr.values.end(), {p.x(), p.y(), p.z()});
      mean_y += p.y() / image.xyz.size();
    }
    spax::write_channel_exr(argv[3], exr);
    std::printf("%s under %s: %zux%zu, mean Y %.6f (spax %s)\n", material.name.c_str(), argv[2], image.width, image.height, mean_y, spax::version());
  } catch (const spax::InputError& e) {
    std::fprintf(stderr, "relight: %s\n", e.what());
    return 2;
  }
  return 0;
}
