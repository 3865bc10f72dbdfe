#include <catch2/catch.hpp>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include "formats/material/exr_maps.hpp"
#include "formats/material/spectral_exr.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;

TEST_CASE("spectral channel names: every writer's number format") {
  CHECK(spectral_channel_wavelength("T.560,000000nm", "T.") == Approx(560.0));
  CHECK(spectral_channel_wavelength("S0.560,000nm", "S0.") == Approx(560.0));
  CHECK(spectral_channel_wavelength("S0.560,0nm", "S0.") == Approx(560.0));
  CHECK(spectral_channel_wavelength("T.562,5nm", "T.") == Approx(562.5));
  CHECK(spectral_channel_wavelength("T.562.5nm", "T.") == Approx(562.5));
  CHECK(spectral_channel_wavelength("S0.5,6e-07m", "S0.") == Approx(560.0));
  CHECK(spectral_channel_wavelength("S0.535,344235e12Hz", "S0.") == Approx(299792458.0 / 535.344235e12 * 1e9));
  CHECK(spectral_channel_wavelength("S1.560,0nm", "S0.") < 0);  // polarised channels are not S0
  CHECK(spectral_channel_wavelength("T.abcnm", "T.") < 0);
  CHECK(spectral_channel_wavelength("R", "T.") < 0);
}

TEST_CASE("spectral EXR round trip, emissive and reflective, and other writers' files") {
  test::TempDir dir;
  SpectralImage image{3, 2, {400, 500, 600}, {}, {}, true};
  for (int i = 0; i < 18; ++i) image.values.push_back(0.1f * static_cast<float>(i) + 0.05f);
  write_spectral_exr(dir / "e.exr", image);
  const SpectralImage back = read_spectral_exr(dir / "e.exr");
  CHECK(back.emissive);
  CHECK(back.wavelengths == image.wavelengths);
  CHECK(back.values == image.values);
  CHECK(back.preview_rgb.empty());

  // A file as another writer would name its channels (unsorted, "560,0nm" and metres), with RGB.
  {
    Imf::Header header(2, 1);
    const char* names[] = {"T.5,6e-07m", "T.450,0nm", "T.700,000nm", "R", "G", "B"};
    float data[2][6] = {{0.56f, 0.45f, 0.70f, 1, 2, 3}, {1.56f, 1.45f, 1.70f, 4, 5, 6}};
    Imf::FrameBuffer frame;
    for (int c = 0; c < 6; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(&data[0][c]), 6 * sizeof(float), 0));
    }
    Imf::OutputFile file((dir / "other.exr").c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(1);
  }
  const SpectralImage other = read_spectral_exr(dir / "other.exr");
  CHECK(!other.emissive);
  REQUIRE(other.wavelengths.size() == 3);
  CHECK(other.wavelengths[0] == Approx(450));
  CHECK(other.wavelengths[1] == Approx(560));
  CHECK(other.values == std::vector<float>{0.45f, 0.56f, 0.70f, 1.45f, 1.56f, 1.70f});
  CHECK(other.preview_rgb == std::vector<float>{1, 2, 3, 4, 5, 6});

  test::write_text(dir / "not.exr", "not an exr");
  CHECK_THROWS_AS(read_spectral_exr(dir / "not.exr"), InputError);
}

TEST_CASE("a material as EXR maps: lossless in f32 with its auxiliary maps, refused over an existing folder") {
  test::TempDir dir;
  Material tile = builtin_material("tile", {24, 3, nullptr});
  std::vector<float> residual(24 * 24), flag(24 * 24);
  for (std::size_t t = 0; t < residual.size(); ++t) residual[t] = 0.001f * static_cast<float>(t), flag[t] = static_cast<float>(t % 3);
  tile.auxiliary = {{"fit_residual", "RMS relative residual", residual}, {"fit_flag", "0 fitted, 1 filled, 2 unseen", flag}};
  export_exr_maps(dir / "maps", tile);
  const Material back = import_exr_maps(dir / "maps");
  REQUIRE(back.auxiliary.size() == 2);
  CHECK(back.auxiliary[0].name == "fit_residual");
  CHECK(back.auxiliary[0].meaning == "RMS relative residual");
  CHECK(back.auxiliary[0].values == residual);
  CHECK(back.auxiliary[1].values == flag);
  test::check_same_svbrdf(dynamic_cast<const SvbrdfWard&>(tile.primary()), dynamic_cast<const SvbrdfWard&>(back.primary()));
  CHECK(back.heightfield.heights() == tile.heightfield.heights());
  CHECK(back.regions == tile.regions);
  CHECK(back.region_names == tile.region_names);
  CHECK_THROWS_WITH(export_exr_maps(dir / "maps", tile), Catch::Matchers::Contains("already exists"));
  std::filesystem::remove(dir / "maps" / "phi.exr");
  CHECK_THROWS_AS(import_exr_maps(dir / "maps"), InputError);
}
