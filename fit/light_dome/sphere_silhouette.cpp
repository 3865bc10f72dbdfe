#include "fit/light_dome/sphere_silhouette.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "spectral/error.hpp"

namespace spax {
namespace {

float bilinear(const cv::Mat& m, double x, double y) {  // x, y in pixel coordinates (centres at + 0.5)
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= m.cols || y0 + 1 >= m.rows) return NAN;
  const double ax = fx - x0, ay = fy - y0;
  return static_cast<float>((1 - ay) * ((1 - ax) * m.at<float>(y0, x0) + ax * m.at<float>(y0, x0 + 1)) +
                            ay * ((1 - ax) * m.at<float>(y0 + 1, x0) + ax * m.at<float>(y0 + 1, x0 + 1)));
}

}  // namespace

SphereInImage sphere_from_silhouette(const std::vector<GreyImage>& images, const SphereCamera& camera, const std::string& name) {
  if (images.empty()) throw InputError(name + ": no images");
  const int w = static_cast<int>(images[0].width), h = static_cast<int>(images[0].height);
  // The brightest value each pixel takes, on a log scale between its 1st and 99.5th
  // percentiles, so the dim edge of a dark ball against a dim background counts as much as the
  // highlights, and lightly smoothed.
  std::vector<float> top(images[0].values.size(), 0.0f);
  for (const GreyImage& im : images)
    for (std::size_t p = 0; p < top.size(); ++p)
      if (std::isfinite(im.values[p])) top[p] = std::max(top[p], im.values[p]);
  std::vector<float> sorted = top;
  auto percentile = [&](double q) {
    const auto at = sorted.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), at, sorted.end());
    return static_cast<double>(*at);
  };
  const double high = percentile(0.995), low = percentile(0.01) + std::max(high, 1e-12) / 256;  // 8 stops at most
  const double span = std::max(std::log(high / low), 1e-6);
  cv::Mat level(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = std::clamp(static_cast<double>(top[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]), low, high);
      level.at<float>(y, x) = static_cast<float>(std::log(v / low) / span);
    }
  cv::GaussianBlur(level, level, cv::Size(5, 5), 1.2);
  cv::Mat grey;
  level.convertTo(grey, CV_8U, 255.0);

  std::vector<cv::Vec3f> circles;
  const int side = std::min(w, h);
  cv::HoughCircles(grey, circles, cv::HOUGH_GRADIENT, 1, side / 4.0, 60, 30, std::max(4, side / 20), side / 2);
  if (circles.empty()) throw InputError(name + ": no sphere silhouette found in the images; give its mask with --mask");
  const double cx = circles[0][0], cy = circles[0][1], r0 = circles[0][2];

  // Along 720 rays: the sub-pixel radii of the three steepest steps within ±25 % of the Hough
  // circle (the silhouette's is among them; reflections inside the ball make the others).
  constexpr int kRays = 720;
  struct Edge { Eigen::Vector2d point; int ray; double strength; };
  std::vector<Edge> edges;
  const double step = 0.25, inner = 0.75 * r0;
  std::vector<double> v, d;
  for (int k = 0; k < kRays; ++k) {
    const double a = 2 * M_PI * k / kRays, dx = std::cos(a), dy = std::sin(a);
    v.clear();
    for (double r = inner; r <= 1.25 * r0; r += step) v.push_back(bilinear(level, cx + 0.5 + r * dx, cy + 0.5 + r * dy));
    d.assign(v.size(), 0.0);
    for (std::size_t i = 1; i + 1 < v.size(); ++i) d[i] = std::isfinite(v[i + 1] - v[i - 1]) ? std::abs(v[i + 1] - v[i - 1]) : 0.0;
    std::vector<std::pair<double, std::size_t>> peaks;
    for (std::size_t i = 2; i + 2 < v.size(); ++i)
      if (d[i] > 0 && d[i] >= d[i - 1] && d[i] > d[i + 1]) peaks.emplace_back(d[i], i);
    std::sort(peaks.rbegin(), peaks.rend());
    for (std::size_t j = 0; j < std::min<std::size_t>(3, peaks.size()); ++j) {
      const std::size_t i = peaks[j].second;
      const double denom = d[i - 1] - 2 * d[i] + d[i + 1];
      const double offset = std::abs(denom) > 1e-12 ? std::clamp(0.5 * (d[i - 1] - d[i + 1]) / denom, -0.5, 0.5) : 0.0;
      const double r = inner + (static_cast<double>(i) + offset) * step;
      edges.push_back({{cx + 0.5 + r * dx, cy + 0.5 + r * dy}, k, d[i]});
    }
  }
  if (edges.size() < 3) throw InputError(name + ": no sphere silhouette found in the images; give its mask with --mask");
  // RANSAC (fixed seed: the same answer every run): the circle through three candidates that
  // the most edge strength lies on (each ray's strongest candidate within 1 px), then the
  // points of the rays within max(1.5 px, 2 % of its radius) of it.
  auto rays_on = [&](const Eigen::Vector3d& c, double tolerance, std::vector<Eigen::Vector2d>* points) {
    std::vector<const Edge*> at(kRays, nullptr);
    for (const Edge& e : edges)
      if (std::abs((e.point - c.head<2>()).norm() - c[2]) <= tolerance) {
        const Edge*& a = at[static_cast<std::size_t>(e.ray)];
        if (!a || e.strength > a->strength) a = &e;
      }
    double strength = 0;
    for (const Edge* e : at)
      if (e) strength += e->strength, points ? points->push_back(e->point) : void();
    return strength;
  };
  std::mt19937 random(20261217);
  std::uniform_int_distribution<std::size_t> pick(0, edges.size() - 1);
  Eigen::Vector3d best_circle(cx, cy, r0);
  double best_strength = rays_on(best_circle, 1.0, nullptr);
  for (int it = 0; it < 2000; ++it) {
    const Eigen::Vector2d& p = edges[pick(random)].point, &q = edges[pick(random)].point, &u = edges[pick(random)].point;
    // The circumcentre of p, q, u.
    const Eigen::Vector2d b = q - p, c = u - p;
    const double den = 2 * (b.x() * c.y() - b.y() * c.x());
    if (std::abs(den) < 1e-9) continue;
    const Eigen::Vector2d o(p.x() + (c.y() * b.squaredNorm() - b.y() * c.squaredNorm()) / den, p.y() + (b.x() * c.squaredNorm() - c.x() * b.squaredNorm()) / den);
    const Eigen::Vector3d circle(o.x(), o.y(), (p - o).norm());
    if (!(circle[2] > 0.5 * r0 && circle[2] < 1.5 * r0)) continue;
    if (const double n = rays_on(circle, 1.0, nullptr); n > best_strength) best_strength = n, best_circle = circle;
  }
  std::vector<Eigen::Vector2d> points;
  rays_on(best_circle, std::max(1.5, 0.02 * best_circle[2]), &points);
  if (points.size() < kRays * 4 / 10)
    throw InputError(name + ": the sphere's silhouette is clear along only " + std::to_string(points.size() * 100 / kRays) +
                     " % of its edge in the images; give its mask with --mask");
  return sphere_from_edge(points, images[0].width, images[0].height, camera, name, "the sphere's silhouette");
}

}  // namespace spax
