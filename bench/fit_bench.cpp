// The per-texel SVBRDF fit: texels/s of spax's fit (variable projection, analytic Jacobian, one
// workspace per thread) against a plain fit with one Ceres Problem per texel (all seven
// parameters, autodiff, one residual block per observation) in the same run, on the same
// synthetic texels (Lambert + anisotropic Ward GM2010, 96 mono observations, 1 % noise) from the
// same starts; and texels/s of the dichromatic backend.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "bench/bench.hpp"
#include "fit/dichromatic/dichromatic_fit.hpp"
#include "fit/svbrdf/synthetic_texels.hpp"
#include "fit/svbrdf/ward_texel_fit.hpp"
#include "spectral/median.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {
namespace {

constexpr std::size_t kObservations = 96;

struct Problem {
  SyntheticTexel truth;
  std::vector<Sample> samples;
  WardShape start;
};

// The baseline's residual: the same relative metric as spax's, every parameter free.
struct WardResidual {
  Eigen::Vector3d wi, wo;
  double value, scale;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    // x: kd, ks, normal θ, normal azimuth, ln αx, ln αy, φ.
    using std::cos, std::sin, std::exp, std::sqrt;
    const T st = sin(x[2]), ct = cos(x[2]), sp = sin(x[3]), cp = cos(x[3]);
    const T n[3] = {st * cp, st * sp, ct};
    // Tangent: holder x projected onto the tangent plane, then turned by φ (LocalFrame's rule).
    T t0[3] = {T(1) - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
    const T tl = sqrt(t0[0] * t0[0] + t0[1] * t0[1] + t0[2] * t0[2]);
    for (T& v : t0) v /= tl;
    const T b0[3] = {n[1] * t0[2] - n[2] * t0[1], n[2] * t0[0] - n[0] * t0[2], n[0] * t0[1] - n[1] * t0[0]};
    const T c = cos(x[6]), s = sin(x[6]);
    T t[3], b[3];
    for (int k = 0; k < 3; ++k) t[k] = c * t0[k] + s * b0[k], b[k] = -s * t0[k] + c * b0[k];
    auto dot = [](const T* a, const Eigen::Vector3d& v) { return a[0] * v.x() + a[1] * v.y() + a[2] * v.z(); };
    const Eigen::Vector3d h = wi + wo;
    const T iz = dot(n, wi), oz = dot(n, wo), hz = dot(n, h), hx = dot(t, h), hy = dot(b, h);
    T model(0);
    if (iz > T(0) && oz > T(0)) {
      const T ax = exp(x[4]), ay = exp(x[5]);
      const T q = (hx * hx / (ax * ax) + hy * hy / (ay * ay)) / (hz * hz);
      const T spec = exp(-q) * h.squaredNorm() * iz / (ax * ay * hz * hz * hz * hz);
      model = x[0] * iz + x[1] * spec;
    }
    residual[0] = (model - value) * scale;
    return true;
  }
};

}  // namespace

int fit(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::stoul(argv[1]) : 20000;
  const std::size_t baseline_count = std::max<std::size_t>(count / 5, 1);
  WardFitSettings set;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0, 1);
  std::vector<Problem> problems(count);
  for (Problem& p : problems) {
    p.truth = random_texel(1, rng);
    p.samples = synthetic_samples(p.truth, set, kObservations, 0.01, rng);
    // The start a photometric-stereo normal and a cluster seed give: normal ~3° off, α ×1.3, φ 15° off.
    const Eigen::Vector3d tilt(gauss(rng), gauss(rng), 0);
    p.start = p.truth.shape;
    p.start.frame = p.truth.shape.frame * Eigen::AngleAxisd(3 * M_PI / 180, tilt.normalized()).toRotationMatrix() *
                    Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.start.alpha_x *= 1.3, p.start.alpha_y /= 1.3;
  }
  const unsigned threads = default_thread_count();
  std::printf("%zu synthetic texels, %zu observations each (Lambert + Ward GM2010, mono, 1 %% noise), %u threads\n", count, kObservations, threads);

  // spax: one workspace per chunk, texels in parallel.
  std::vector<double> residual(count);
  std::vector<int> iterations(count);
  const Stopwatch ours;
  parallel_for(count, [&](std::size_t b, std::size_t e) {
    WardObservations obs;
    WardFitWorkspace work;
    for (std::size_t t = b; t < e; ++t) {
      obs.assign(problems[t].samples, 1, set.epsilon);
      const WardTexelFit f = fit_ward_texel(obs, problems[t].start, set, work);
      residual[t] = f.rel_rms, iterations[t] = f.iterations;
    }
  });
  const double ours_s = ours.seconds();

  // Baseline: one ceres::Problem per texel, same residual, same start (kd, ks solved at it).
  std::vector<double> baseline_residual(baseline_count);
  const Stopwatch base;
  parallel_for(baseline_count, [&](std::size_t b, std::size_t e) {
    WardObservations obs;
    WardFitWorkspace work;
    for (std::size_t t = b; t < e; ++t) {
      const Problem& p = problems[t];
      obs.assign(p.samples, 1, set.epsilon);
      const WardTexelFit seed = evaluate_ward_shape(obs, p.start, set, work);
      const Eigen::Vector3d n = p.start.frame.col(2);
      double x[7] = {seed.kd[0], seed.ks[0], std::acos(std::clamp(n.z(), -1.0, 1.0)), std::atan2(n.y(), n.x()), std::log(p.start.alpha_x),
                     std::log(p.start.alpha_y), ward_shape_phi(p.start)};
      ceres::Problem problem;
      for (std::size_t k = 0; k < obs.size(); ++k)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<WardResidual, 1, 7>(new WardResidual{obs.wi[k], obs.wo[k], obs.value[k], obs.scale[k]}),
                                 nullptr, x);
      ceres::Solver::Options options;
      options.linear_solver_type = ceres::DENSE_QR;
      options.max_num_iterations = 50;
      options.num_threads = 1;
      ceres::Solver::Summary summary;
      ceres::Solve(options, &problem, &summary);
      baseline_residual[t] = std::sqrt(2 * summary.final_cost / static_cast<double>(obs.size()));
    }
  });
  const double base_s = base.seconds();

  // The dichromatic backend on the same texels' samples (true normals).
  SampleStore store;
  store.width = count, store.height = 1;
  store.bands.push_back({"white", "", 0});
  store.offsets.push_back(0);
  PhotometricNormals normals;
  for (const Problem& p : problems) {
    store.samples.insert(store.samples.end(), p.samples.begin(), p.samples.end());
    store.offsets.push_back(store.samples.size());
    normals.normal.push_back(p.truth.shape.frame.col(2).cast<float>()), normals.albedo.push_back(1), normals.solved.push_back(1);
  }
  const Stopwatch dichromatic;
  const DichromaticFit d = fit_dichromatic(store, normals, 0);
  const double dichromatic_s = dichromatic.seconds();

  const double rate = static_cast<double>(count) / ours_s, base_rate = static_cast<double>(baseline_count) / base_s;
  const double dich_rate = static_cast<double>(count) / dichromatic_s;
  std::vector<double> ours_on_baseline_texels(residual.begin(), residual.begin() + static_cast<std::ptrdiff_t>(baseline_count));
  std::vector<double> its(iterations.begin(), iterations.end());
  std::printf("spax fit:        %9.0f texels/s (%.2f s), median relative residual %.5f, median %g iterations\n", rate, ours_s, median(residual, 0.0), median(its, 0.0));
  std::printf("Ceres per texel: %9.0f texels/s (%.2f s over %zu texels), median relative residual %.5f (spax on the same texels %.5f)\n",
              base_rate, base_s, baseline_count, median(baseline_residual, 0.0), median(ours_on_baseline_texels, 0.0));
  std::printf("ratio:           %9.2f x\n", rate / base_rate);
  std::printf("dichromatic:     %9.0f texels/s (%.2f s)\n", dich_rate, dichromatic_s);
  (void)d;
  std::printf("{\"bench\": \"fit\", \"threads\": %u, \"observations\": %zu, \"texels_per_s\": %.1f, \"baseline_texels_per_s\": %.1f, \"ratio\": %.3f, "
              "\"median_rel_residual\": %.6f, \"baseline_median_rel_residual\": %.6f, \"dichromatic_texels_per_s\": %.1f}\n",
              threads, kObservations, rate, base_rate, rate / base_rate, median(ours_on_baseline_texels, 0.0), median(baseline_residual, 0.0), dich_rate);
  return 0;
}

}  // namespace spax::bench
