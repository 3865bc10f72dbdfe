#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "fit/btf/btf_hole_fill.hpp"
#include "fit/btf/btf_resample.hpp"
#include "fit/btf/btf_scan.hpp"
#include "fit/btf/synthetic_btf_capture.hpp"
#include "formats/measured/bonn_btf.hpp"
#include "formats/measured/bonn_btf_material.hpp"
#include "formats/material/spax_material.hpp"
#include "render/material/btf_representation.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/reflectance_rgb.hpp"
#include "spectral/rgb_space.hpp"
#include "spectral/linear_basis.hpp"

using namespace spax;

namespace {

const std::vector<DirectionRing> kSmallRings = {{0, 1, 0}, {20, 6, 0}, {40, 8, 0}, {60, 12, 15}};

Heightfield flat(std::size_t w, std::size_t h) { return Heightfield(w, h, 1.0, std::vector<float>(w * h, 0.0f)); }

// The synthetic capture made Lambertian (ks = 0) and untilted: its resampled BTF is kd everywhere.
SyntheticBtfCapture lambertian_capture(std::size_t side) {
  SyntheticBtfCapture c = synthetic_btf_capture(side, side, 3);
  for (std::size_t t = 0; t < c.texels.size(); ++t) {
    for (double& ks : c.texels[t].ks) ks = 0;
    c.texels[t].shape.frame = ward_frame(Eigen::Vector3d::UnitZ(), 0);
    for (std::uint64_t i = c.store.offsets[t]; i < c.store.offsets[t + 1]; ++i) {
      Sample& s = c.store.samples[i];
      s.value = static_cast<float>(c.value(t, s.band, s.wi.cast<double>(), s.wo.cast<double>()));
    }
  }
  return c;
}

}  // namespace

TEST_CASE("direction rings: exact at the sampled directions, weights that sum to 1 between them") {
  const std::vector<BtfDirection> dome = dome1_directions();
  REQUIRE(dome.size() == 151);
  const DirectionInterpolation interpolation(dome);
  for (std::size_t i = 0; i < dome.size(); ++i) {
    const DirectionWeights w = interpolation.weights(direction_vector(dome[i]));
    double at_i = 0;
    for (int k = 0; k < w.count; ++k)
      if (w.index[k] == i) at_i += w.weight[k];
    CHECK(at_i == Approx(1).margin(1e-4));
  }
  for (double theta : {3.0, 17.0, 41.0, 74.0, 85.0})
    for (double phi : {0.0, 100.0, 359.0}) {
      const DirectionWeights w = interpolation.weights(spherical_direction(theta * M_PI / 180, phi * M_PI / 180));
      double sum = 0;
      for (int k = 0; k < w.count; ++k) {
        CHECK(w.weight[k] >= 0);
        sum += w.weight[k];
      }
      CHECK(sum == Approx(1).margin(1e-6));
    }
  CHECK_THROWS_AS(DirectionInterpolation({{2.0f, 0.0f}}), InputError);  // below the horizon
}

TEST_CASE("BTF resampling: a Lambertian texel resamples to its albedo at every pair; confidence falls away from the captured views") {
  const SyntheticBtfCapture c = lambertian_capture(4);
  const Heightfield surface = flat(4, 4);
  const std::vector<BtfDirection> rings = ring_directions(kSmallRings);
  const BtfResampler resampler(c.store, surface, 0, rings, rings);
  ResampledBlock block;
  resampler.resample(0, 16, block);
  REQUIRE(block.rows == rings.size() * rings.size());
  double worst = 0;
  for (std::size_t t = 0; t < 16; ++t)
    for (std::size_t r = 0; r < block.rows; ++r)
      for (std::size_t b = 0; b < 4; ++b) worst = std::max(worst, std::abs(block.values[(t * block.rows + r) * 4 + b] / c.texels[t].kd[b] - 1));
  CHECK(worst < 1e-4);
  // The captured views lie in the plane φ = 0/180°: a view at φ = 90°, 60° off the normal, is far from all of them.
  const std::size_t near_view = 0, far_view = 1 + 6 + 8 + 3;  // the pole; ring 60° at azimuth 15 + 3·30 = 105°
  double near = 0, far = 0;
  for (std::size_t l = 0; l < rings.size(); ++l) near += block.confidence[near_view * rings.size() + l], far += block.confidence[far_view * rings.size() + l];
  CHECK(near > 4 * far);
  for (float v : block.confidence) CHECK((v >= 0 && v <= 1));
}

TEST_CASE("BTF hole filling: holes of a Lambertian capture come back close to the albedo") {
  SyntheticBtfCapture c = lambertian_capture(8);
  const SampleStore thinned = thin_samples(c.store, 0.3);
  CHECK(thinned.samples.size() < c.store.samples.size() * 0.75);
  CHECK(thinned.samples.size() > c.store.samples.size() * 0.65);
  const Heightfield surface = flat(8, 8);
  const std::vector<BtfDirection> rings = ring_directions(kSmallRings);
  const BtfResampler resampler(thinned, surface, 0, rings, rings);
  ResampledBlock block;
  resampler.resample(0, 64, block);
  const BtfHoleFiller filler(block, 0);
  filler.fill(block);
  double worst = 0;
  for (std::size_t t = 0; t < 64; ++t)
    for (std::size_t r = 0; r < block.rows; ++r) worst = std::max(worst, std::abs(block.values[(t * block.rows + r) * 4] / c.texels[t].kd[0] - 1));
  std::printf("hole filling, Lambertian, 30 %% of samples removed: worst relative error %.4f\n", worst);
  CHECK(worst < 0.03);
}

TEST_CASE("btf-dfmf representation: values decode DFMF at the sampled pairs; bilinear between texels; exact through .spax and .btf") {
  const SyntheticBtfCapture c = synthetic_btf_capture(6, 5, 2);
  BtfScanOptions o;
  o.sampling = kSmallRings;
  o.dfmf.components = 8;
  const Heightfield surface = flat(6, 5);
  const BtfScanResult r = scan_btf(c.store, surface, o);
  CHECK(r.compression.passes == 3);
  const DfmfBtf& btf = r.compression.btf;
  const Eigen::MatrixXf basis = hat_basis({450, 550, 650}, WavelengthGrid::range(380, 780, 10)).cast<float>();
  const BtfDfmfRepresentation rep(btf, WavelengthGrid::range(380, 780, 10), basis);
  std::vector<double> v(3);
  std::vector<float> decoded(3);
  for (std::size_t t : {0u, 7u, 29u})
    for (std::size_t view : {0u, 9u})
      for (std::size_t light : {3u, 20u}) {
        rep.values(t, direction_vector(btf.lights[light]), direction_vector(btf.views[view]), v);
        btf.decode(t, view, light, decoded.data());
        for (int b = 0; b < 3; ++b) CHECK(v[b] == Approx(decoded[b]).epsilon(1e-5).margin(1e-6));
      }
  Material m;
  m.name = "synthetic";
  m.heightfield = Heightfield(6, 5, 0.25, std::vector<float>(30, 0.125f));
  m.representations.push_back(std::make_shared<BtfDfmfRepresentation>(btf, WavelengthGrid::range(380, 780, 10), basis));
  const auto dir = std::filesystem::temp_directory_path() / "spax_btf_backend_test";
  std::filesystem::create_directories(dir);
  for (bool half : {false, true}) {
    SpaxWriteOptions wo_;
    wo_.half = half;
    write_spax(dir / "m.spax", m, wo_);
    const Material back = read_spax(dir / "m.spax");
    const auto* rb = dynamic_cast<const BtfDfmfRepresentation*>(&back.primary());
    REQUIRE(rb);
    CHECK(rb->spectral_basis() == basis);
    for (std::size_t ch = 0; ch < btf.channels.size(); ++ch) {
      const DfmfChannel &x = btf.channels[ch], &y = rb->btf().channels[ch];
      CHECK(x.S == y.S);  // singular values stay f32
      if (!half) CHECK(((x.U == y.U) && (x.SxV == y.SxV)));
      else CHECK(((x.U - y.U).cwiseAbs().maxCoeff() <= 1e-3f * (1 + x.U.cwiseAbs().maxCoeff()) && (x.SxV - y.SxV).cwiseAbs().maxCoeff() <= 1e-3f * (1 + x.SxV.cwiseAbs().maxCoeff())));
    }
  }
  // .spax → .btf → material: factors, basis and heights exactly (f32 factors).
  write_bonn_dfmf(dir / "m.btf", bonn_from_material(m, "m.btf"), false);
  const Material from_btf = material_from_bonn(read_bonn_btf(dir / "m.btf"), "m.btf");
  const auto* rf = dynamic_cast<const BtfDfmfRepresentation*>(&from_btf.primary());
  REQUIRE(rf);
  CHECK(rf->spectral_basis() == basis);
  CHECK(from_btf.heightfield.heights() == m.heightfield.heights());
  CHECK(from_btf.heightfield.pitch() == Approx(0.25));
  CHECK(rf->btf().channels[1].SxV == btf.channels[1].SxV);
  std::filesystem::remove_all(dir);
}

TEST_CASE("RGB and wavelength channels get linear spectral bases that give their channels back") {
  const WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const auto weights = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), grid);
  const ReflectanceToRgb to_rgb = ReflectanceToRgb::make(RgbSpace::by_name("srgb"), weights);
  const Eigen::MatrixXd b = smooth_rgb_basis(to_rgb);
  for (int j = 0; j < 3; ++j) {
    const std::vector<double> s(b.col(j).data(), b.col(j).data() + b.rows());
    const Eigen::Vector3d rgb = to_rgb.rgb(s);
    for (int i = 0; i < 3; ++i) CHECK(rgb[i] == Approx(i == j ? 1.0 : 0.0).margin(1e-9));
  }
  const Eigen::MatrixXd hats = hat_basis({400, 500, 700}, grid);
  CHECK(hats(12, 1) == Approx(1));                   // 500 nm
  CHECK(hats(17, 1) == Approx(0.75));                // 550 nm: a quarter of the way to 700
  CHECK(hats.rowwise().sum().minCoeff() == Approx(1));  // a constant channel vector is a constant spectrum
}
