#include "fit/atlas/chart_flattening.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "render/surface/convex_hull.hpp"

namespace spax {
namespace {

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y());
}

// The chart's vertices numbered locally, its faces in that numbering.
FlatChart local_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces) {
  FlatChart chart;
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  for (std::uint32_t f : faces) {
    std::array<std::uint32_t, 3> t;
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = local.emplace(mesh.faces[f][k], static_cast<std::uint32_t>(chart.vertices.size()));
      if (fresh) chart.vertices.push_back(mesh.faces[f][k]);
      t[k] = it->second;
    }
    chart.faces.push_back(t);
  }
  return chart;
}

// The map's folds counted, its area made the surface's, and the chart turned into its smallest
// bounding rectangle, lower-left corner at 0.
void finish_chart(const TriangleMesh& mesh, FlatChart& chart) {
  auto position = [&](std::uint32_t v) { return Vec3(mesh.positions[chart.vertices[v]].cast<double>()); };
  double plane = 0, surface = 0;
  for (const auto& t : chart.faces) {
    const double s = signed_area(chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]);
    plane += s, surface += (position(t[1]) - position(t[0])).cross(position(t[2]) - position(t[0])).norm() / 2;
    if (!(s > 0)) ++chart.flipped, chart.flipped_area -= s;
  }
  if (plane < 0) {  // mirrored as a whole: the faces counted above are the unflipped ones
    for (auto& q : chart.uv) q.y() = -q.y();
    chart.flipped = chart.faces.size() - chart.flipped;
    double area = 0;
    for (const auto& t : chart.faces) area += std::max(0.0, -signed_area(chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]));
    plane = -plane, chart.flipped_area = area;
  }
  const double k = plane > 0 ? std::sqrt(surface / plane) : 1;
  chart.flipped_area *= k * k;
  for (auto& q : chart.uv) q *= k;
  // A map that crushed the chart (its area in the plane a sliver of the surface's) is no map:
  // scaled up it would span far more than the chart does in space.
  Eigen::Vector3d low3 = Eigen::Vector3d::Constant(INFINITY), high3 = -low3;
  for (std::uint32_t v = 0; v < chart.vertices.size(); ++v) low3 = low3.cwiseMin(position(v)), high3 = high3.cwiseMax(position(v));
  Eigen::Vector2d low2 = Eigen::Vector2d::Constant(INFINITY), high2 = -low2;
  for (const auto& q : chart.uv) low2 = low2.cwiseMin(q), high2 = high2.cwiseMax(q);
  if (!(plane > 1e-9 * surface) || !((high2 - low2).norm() <= 4 * (high3 - low3).norm() + 1e-9)) {
    for (auto& q : chart.uv) q = Eigen::Vector2d::Zero();
    chart.flipped = chart.faces.size(), chart.flipped_area = INFINITY, chart.size = Eigen::Vector2d::Zero();
    return;
  }
  // The smallest bounding rectangle has a side on the convex hull (Freeman & Shapira 1975).
  const std::vector<Eigen::Vector2d> hull = convex_hull(chart.uv);
  double best = INFINITY;
  Eigen::Matrix2d turn = Eigen::Matrix2d::Identity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    if (!(edge.norm() > 0)) continue;
    const Eigen::Vector2d u = edge.normalized(), v(-u.y(), u.x());
    double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
    for (const auto& h : hull) u0 = std::min(u0, h.dot(u)), u1 = std::max(u1, h.dot(u)), v0 = std::min(v0, h.dot(v)), v1 = std::max(v1, h.dot(v));
    if ((u1 - u0) * (v1 - v0) < best) {
      best = (u1 - u0) * (v1 - v0);
      turn.row(0) = u.transpose(), turn.row(1) = v.transpose();
      if (v1 - v0 > u1 - u0) turn.row(0) = v.transpose(), turn.row(1) = -u.transpose();  // longer side along u
    }
  }
  Eigen::Vector2d lowest = Eigen::Vector2d::Constant(INFINITY), highest = -lowest;
  for (auto& q : chart.uv) q = turn * q, lowest = lowest.cwiseMin(q), highest = highest.cwiseMax(q);
  for (auto& q : chart.uv) q -= lowest;
  chart.size = highest - lowest;
}

}  // namespace

FaceStretch face_stretch(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const double a2 = 2 * signed_area(q0, q1, q2);
  if (!(std::abs(a2) > 0)) return {INFINITY, INFINITY};
  const Vec3 ss = (p0 * (q1.y() - q2.y()) + p1 * (q2.y() - q0.y()) + p2 * (q0.y() - q1.y())) / a2;
  const Vec3 st = (p0 * (q2.x() - q1.x()) + p1 * (q0.x() - q2.x()) + p2 * (q1.x() - q0.x())) / a2;
  const double a = ss.dot(ss), b = ss.dot(st), c = st.dot(st);
  const double root = std::sqrt(std::max(0.0, (a - c) * (a - c) + 4 * b * b));
  return {std::sqrt((a + c) / 2), std::sqrt(std::max(0.0, (a + c + root) / 2))};
}

FlatChart flatten_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces) {
  FlatChart chart = local_chart(mesh, faces);
  const std::size_t n = chart.vertices.size();
  auto position = [&](std::uint32_t v) { return Vec3(mesh.positions[chart.vertices[v]].cast<double>()); };
  // Pins: the two vertices farthest apart along the chart's principal direction, placed at
  // their distance on the u axis (the map is defined up to a similarity; these fix it).
  Vec3 mean = Vec3::Zero();
  for (std::size_t v = 0; v < n; ++v) mean += position(static_cast<std::uint32_t>(v));
  mean /= static_cast<double>(n);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t v = 0; v < n; ++v) scatter += (position(static_cast<std::uint32_t>(v)) - mean) * (position(static_cast<std::uint32_t>(v)) - mean).transpose();
  const Vec3 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  std::uint32_t pin[2] = {0, 0};
  double low = INFINITY, high = -INFINITY;
  for (std::uint32_t v = 0; v < n; ++v) {
    const double s = (position(v) - mean).dot(axis);
    if (s < low) low = s, pin[0] = v;
    if (s > high) high = s, pin[1] = v;
  }
  chart.uv.assign(n, Eigen::Vector2d::Zero());
  if (pin[0] == pin[1]) {  // every vertex in one place: no map
    chart.flipped = chart.faces.size(), chart.flipped_area = INFINITY;
    return chart;
  }
  const Eigen::Vector2d pinned[2] = {{0, 0}, {(position(pin[1]) - position(pin[0])).norm(), 0}};
  // Unknowns: (u, v) of every vertex but the pins. Per face, the conformality residual
  // Σ_j W_j U_j / √(2A) (complex W_j from the face's own plane: Lévy et al., eq. 4) as two real rows.
  std::vector<int> unknown(n, -1);
  int count = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (v != pin[0] && v != pin[1]) unknown[v] = count++;
  std::vector<Eigen::Triplet<double>> rows;
  std::vector<double> b;
  std::size_t row = 0;
  for (const auto& t : chart.faces) {
    const Vec3 p0 = position(t[0]), p1 = position(t[1]), p2 = position(t[2]);
    const Vec3 e1 = p1 - p0, normal = e1.cross(p2 - p0);
    const double twice_area = normal.norm();
    if (!(twice_area > 0)) continue;
    const Vec3 x = e1.normalized(), y = normal.normalized().cross(x);
    const std::complex<double> z[3] = {{0, 0}, {e1.norm(), 0}, {(p2 - p0).dot(x), (p2 - p0).dot(y)}};
    const std::complex<double> w[3] = {z[2] - z[1], z[0] - z[2], z[1] - z[0]};
    const double scale = 1 / std::sqrt(twice_area);
    double fixed[2] = {0, 0};
    for (int j = 0; j < 3; ++j) {
      const double a = w[j].real() * scale, c = w[j].imag() * scale;
      const std::uint32_t v = t[j];
      if (unknown[v] >= 0) {
        rows.emplace_back(static_cast<int>(row), 2 * unknown[v], a), rows.emplace_back(static_cast<int>(row), 2 * unknown[v] + 1, -c);
        rows.emplace_back(static_cast<int>(row + 1), 2 * unknown[v], c), rows.emplace_back(static_cast<int>(row + 1), 2 * unknown[v] + 1, a);
      } else {
        const Eigen::Vector2d& q = pinned[v == pin[0] ? 0 : 1];
        fixed[0] += a * q.x() - c * q.y(), fixed[1] += c * q.x() + a * q.y();
      }
    }
    b.push_back(-fixed[0]), b.push_back(-fixed[1]);
    row += 2;
  }
  Eigen::SparseMatrix<double> a(static_cast<int>(row), 2 * count);
  a.setFromTriplets(rows.begin(), rows.end());
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), static_cast<int>(b.size()));
  Eigen::SparseMatrix<double> normal_matrix = a.transpose() * a;
  // A vertex only on faces of no area has no row: a whisker of regularisation keeps the system
  // definite (it lands at the origin's side, in a face that covers nothing).
  double trace = 0;
  for (int k = 0; k < normal_matrix.outerSize(); ++k) trace += normal_matrix.coeff(k, k);
  for (int k = 0; k < normal_matrix.outerSize(); ++k) normal_matrix.coeffRef(k, k) += 1e-12 * trace / std::max(1, 2 * count);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal_matrix);
  const Eigen::VectorXd solution = solver.solve(a.transpose() * bv);
  for (std::uint32_t v = 0; v < n; ++v)
    chart.uv[v] = unknown[v] >= 0 ? Eigen::Vector2d(solution[2 * unknown[v]], solution[2 * unknown[v] + 1]) : pinned[v == pin[0] ? 0 : 1];
  if (solver.info() != Eigen::Success || !solution.allFinite()) {
    chart.uv.assign(n, Eigen::Vector2d::Zero());
    chart.flipped = chart.faces.size(), chart.flipped_area = INFINITY;
    return chart;
  }
  finish_chart(mesh, chart);
  return chart;
}

FlatChart project_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces) {
  FlatChart chart = local_chart(mesh, faces);
  Vec3 normal = Vec3::Zero();
  for (const auto& t : chart.faces) {
    const Vec3 a = mesh.positions[chart.vertices[t[0]]].cast<double>();
    normal += (mesh.positions[chart.vertices[t[1]]].cast<double>() - a).cross(mesh.positions[chart.vertices[t[2]]].cast<double>() - a);
  }
  const Vec3 n = normal.squaredNorm() > 0 ? Vec3(normal.normalized()) : Vec3(Vec3::UnitZ());
  const Vec3 x = n.unitOrthogonal(), y = n.cross(x);
  for (std::uint32_t v : chart.vertices) chart.uv.emplace_back(mesh.positions[v].cast<double>().dot(x), mesh.positions[v].cast<double>().dot(y));
  finish_chart(mesh, chart);
  return chart;
}

}  // namespace spax
