#include "fit/svbrdf/photometric_stereo.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "spectral/parallel.hpp"

namespace spax {

PhotometricNormals photometric_stereo(const SampleStore& store, std::uint16_t band, double outlier_sigmas) {
  const std::size_t texels = store.texels();
  PhotometricNormals out{std::vector<Eigen::Vector3f>(texels, Eigen::Vector3f::UnitZ()), std::vector<float>(texels, 0.0f),
                         std::vector<std::uint8_t>(texels, 0), std::vector<float>(texels, 0.0f),
                         std::vector<float>(texels, 0.0f)};
  parallel_for(texels, [&](std::size_t begin, std::size_t end) {
    std::vector<const Sample*> use;
    std::vector<double> residual, sorted;
    for (std::size_t t = begin; t < end; ++t) {
      use.clear();
      for (const Sample& s : store.of(t))
        if (s.band == band) use.push_back(&s);
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      bool ok = false;
      for (int round = 0; round < 4; ++round) {
        if (use.size() < 6) break;
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        for (const Sample* s : use) {
          const Eigen::Vector3d l = s->wi.cast<double>();
          normal += s->weight * l * l.transpose(), rhs += s->weight * s->value * l;
        }
        // Well spread: the smallest eigenvalue must not vanish against the largest.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal);
        if (!(eig.eigenvalues()(0) > 1e-3 * eig.eigenvalues()(2))) break;
        b = normal.ldlt().solve(rhs);
        ok = b.norm() > 0 && b.allFinite();
        if (!ok || round == 3) break;
        // Robust σ of the residuals, relative to each sample's own noise.
        residual.clear();
        for (const Sample* s : use) residual.push_back((s->value - b.dot(s->wi.cast<double>())) * std::sqrt(static_cast<double>(s->weight)));
        sorted = residual;
        for (double& v : sorted) v = std::abs(v);
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
        const double sigma = std::max(1.4826 * sorted[sorted.size() / 2], 1.0);  // never below the noise itself
        std::size_t kept = 0;
        for (std::size_t i = 0; i < use.size(); ++i)
          if (std::abs(residual[i]) <= outlier_sigmas * sigma) use[kept++] = use[i];
        if (kept == use.size()) break;
        use.resize(kept);
      }
      if (!ok) continue;
      out.albedo[t] = static_cast<float>(b.norm());
      out.normal[t] = (b / b.norm()).cast<float>();
      out.solved[t] = 1;
      double sum2 = 0;
      Eigen::Matrix3d ltl = Eigen::Matrix3d::Zero();
      for (const Sample* s : use) {
        const Eigen::Vector3d l = s->wi.cast<double>();
        sum2 += std::pow(s->value - b.dot(l), 2), ltl += l * l.transpose();
      }
      const double rho = b.norm();
      out.residual[t] = static_cast<float>(std::sqrt(sum2 / static_cast<double>(use.size())) / rho);
      const Eigen::Vector3d n = b / rho;
      const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - n * n.transpose();
      // The normal's uncertainty counts every lit sample, the dropped ones too: where highlights
      // had to be left out, the Lambertian normal is least sure.
      double all2 = 0;
      std::size_t lit = 0;
      for (const Sample& s : store.of(t))
        if (s.band == band && b.dot(s.wi.cast<double>()) > 0) all2 += std::pow(s.value - b.dot(s.wi.cast<double>()), 2), ++lit;
      const double variance = all2 / static_cast<double>(std::max<std::size_t>(lit, 4) - 3);
      out.normal_sigma[t] = static_cast<float>(std::sqrt(variance * (tangent * ltl.inverse() * tangent).trace() / 2) / rho);
    }
  });
  return out;
}

}  // namespace spax
