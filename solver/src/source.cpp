#include "source.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace mfp::solver::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The radius of a node's disc, in its metric: one spacing (the support of a linear element's hat).
constexpr double kDiscRadius = 1.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// f over the ellipse {p + rho r (h1 cos t e1 + h2 sin t e2) : r <= 1} of a node's metric,
// in polar coordinates (r, t); NaN where f is not finite or refuses the point.
struct Disc {
  const ScalarFunction& f;
  Vec2 p;
  core::Principal pr;
  double rho;
  mutable std::size_t evaluations = 0;

  double at(double r, double t) const {
    ++evaluations;
    try {
      const double v = f(p + rho * r * (pr.h1 * std::cos(t) * pr.e1 + pr.h2 * std::sin(t) * pr.e2));
      return std::isfinite(v) ? v : kNaN;
    } catch (const core::InputError&) {
      return kNaN;
    }
  }
};

// The two-ring rule for the hat-weighted mean: the Gauss rule of the weight r (1 - r) on
// [0, 1] with two nodes (1/2 -+ sqrt(1/20), equal weights; exact for degree 3 in r) and six
// angles per ring, the outer ring turned by 30 degrees. Exact for f of degree 3. Returns the
// two ring means.
struct Rings {
  double inner = 0.0, outer = 0.0;
  // Each ring's third angular harmonic, (1/6) sum_k (-1)^k f_k: of order (r rho h)^3 times
  // the third derivatives for a resolved f, large where a kink or a singularity crosses the disc.
  double inner_alternating = 0.0, outer_alternating = 0.0;
  bool finite = true;
};

constexpr double kInner = 0.5 - 0.22360679774997896964;  // 1/2 - sqrt(1/20)
constexpr double kOuter = 0.5 + 0.22360679774997896964;

Rings two_rings(const Disc& d) {
  Rings out;
  for (int k = 0; k < 6; ++k) {
    const double a = d.at(kInner, k * std::numbers::pi / 3.0), b = d.at(kOuter, (k + 0.5) * std::numbers::pi / 3.0);
    if (std::isnan(a) || std::isnan(b)) out.finite = false;
    out.inner += a / 6.0;
    out.outer += b / 6.0;
    out.inner_alternating += (k % 2 == 0 ? a : -a) / 6.0;
    out.outer_alternating += (k % 2 == 0 ? b : -b) / 6.0;
  }
  return out;
}

// A polar cell [r0, r1] x [t0, t1] of the disc with the integrals of (1 - r) r f and of
// (1 - r) r over its finite samples by the 3 x 3 Gauss rule, and the difference from the
// 2 x 2 rule as its error.
struct Cell {
  double r0, r1, t0, t1;
  double g = 0.0, w = 0.0, error = 0.0;
  long id = 0;  // creation order: ties of error are split by it (a deterministic order)
};

void integrate(const Disc& d, Cell& c) {
  static constexpr double kX3[3] = {0.11270166537925831148, 0.5, 0.88729833462074168852};
  static constexpr double kW3[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  static constexpr double kX2[2] = {0.21132486540518711775, 0.78867513459481288225};
  const double dr = c.r1 - c.r0, dt = c.t1 - c.t0;
  auto sample = [&](double xr, double xt, double weight, double& g, double& w) {
    const double r = c.r0 + xr * dr;
    const double v = d.at(r, c.t0 + xt * dt);
    if (std::isnan(v)) return;
    const double hat = (1.0 - r) * r * weight * dr * dt;
    g += hat * v;
    w += hat;
  };
  double g3 = 0.0, w3 = 0.0, g2 = 0.0, w2 = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sample(kX3[a], kX3[b], kW3[a] * kW3[b], g3, w3);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) sample(kX2[a], kX2[b], 0.25, g2, w2);
  c.g = g3;
  c.w = w3;
  c.error = std::abs(g3 - g2);
}

struct Worse {
  bool operator()(const Cell& a, const Cell& b) const { return a.error < b.error || (a.error == b.error && a.id > b.id); }
};

// The hat-weighted mean by adaptive cubature: 16 cells (two annuli, eight sectors), then the
// cell of largest error split in four until the summed error is below `tolerance` x
// (|integral| + scale x the hat's integral) or about 2000 evaluations are spent. NaN when no
// sample is finite.
double adaptive_mean(const Disc& d, double scale) {
  constexpr double kTolerance = 1e-2;
  constexpr std::size_t kBudget = 2000;
  std::priority_queue<Cell, std::vector<Cell>, Worse> cells;
  long next_id = 0;
  double g = 0.0, w = 0.0, error = 0.0;
  auto add = [&](Cell c) {
    c.id = next_id++;
    integrate(d, c);
    g += c.g;
    w += c.w;
    error += c.error;
    cells.push(c);
  };
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < 8; ++k) add({0.5 * a, 0.5 * (a + 1), k * kTwoPi / 8.0, (k + 1) * kTwoPi / 8.0});
  const double hat_integral = kTwoPi / 6.0;
  const std::size_t limit = d.evaluations + kBudget;
  while (error > kTolerance * (std::abs(g) + scale * hat_integral) && d.evaluations + 52 <= limit) {
    const Cell c = cells.top();
    cells.pop();
    g -= c.g;
    w -= c.w;
    error -= c.error;
    const double rm = 0.5 * (c.r0 + c.r1), tm = 0.5 * (c.t0 + c.t1);
    add({c.r0, rm, c.t0, tm});
    add({rm, c.r1, c.t0, tm});
    add({c.r0, rm, tm, c.t1});
    add({rm, c.r1, tm, c.t1});
  }
  return w > 0.0 ? g / w : kNaN;
}

}  // namespace

NodeSources node_sources(const core::PointCloud& cloud, const StencilBuilder& stencils, const ScalarFunction& f,
                         const std::vector<double>& point, SourceRule rule, bool parallel) {
  NodeSources out;
  out.load = point;
  out.defect = point;
  if (!f) return out;
  // The scale of f: the median |f| over the interior nodes, at least 1e-3 x its 99.9th
  // percentile (a change of f below a small fraction of it is not a feature the cloud must
  // resolve: the exponentially small tail of a peak's source; the percentile, not the
  // largest, because next to a singularity the largest is as large as a node is close).
  std::vector<double> magnitudes;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.kind[i] == core::NodeKind::Interior) magnitudes.push_back(std::abs(point[i]));
  if (magnitudes.empty()) return out;
  auto percentile = [&](double q) {
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), magnitudes.begin() + k, magnitudes.end());
    return magnitudes[static_cast<std::size_t>(k)];
  };
  const double scale = std::max(percentile(0.5), 1e-3 * percentile(0.999));
  // Where the rings' mean differs from f(x_i) by more than a quarter of |mean| + |f(x_i)| +
  // the scale, or the rings disagree with each other (or alternate) by as much, f(x_i) is
  // no value of the data at the node's scale.
  constexpr double kResolved = 0.25;
  std::vector<char> unresolved(cloud.size(), 0);
  core::parallel_for(0, cloud.size(), parallel, [&](std::size_t i) {
    if (cloud.kind[i] != core::NodeKind::Interior) return;
    const core::Metric2& m = cloud.metric[i];
    const double rho = std::min(kDiscRadius, 0.95 * stencils.boundary_distance(cloud.uv[i], m, kDiscRadius / 0.95));
    if (!(rho > 0.05)) return;  // on the boundary, in effect: the point value
    const Disc disc{f, cloud.uv[i], m.principal(), rho};
    const double f0 = point[i];
    const Rings rings = two_rings(disc);
    // For a resolved f the ring means grow as f0 + c r^2 (+ O(r^4)): the outer ring's mean
    // predicted from the centre and the inner ring's must match it.
    const double predicted = f0 + (rings.inner - f0) * (kOuter * kOuter) / (kInner * kInner);
    const double mean = 0.5 * (rings.inner + rings.outer);
    const double size = std::abs(f0) + std::abs(mean) + scale;
    const bool resolved = rings.finite && std::abs(mean - f0) <= kResolved * size &&
                          std::abs(rings.outer - predicted) <= kResolved * size &&
                          std::abs(rings.inner_alternating) + std::abs(rings.outer_alternating) <= kResolved * size;
    if (resolved) {
      if (rule == SourceRule::Mean) out.load[i] = mean;
      return;
    }
    unresolved[i] = 1;
    const double integrated = adaptive_mean(disc, scale);
    if (std::isnan(integrated)) return;  // no finite sample: the point value (finite: it was checked)
    out.load[i] = out.defect[i] = integrated;
  });
  out.unresolved = static_cast<std::size_t>(std::count(unresolved.begin(), unresolved.end(), 1));
  return out;
}

}  // namespace mfp::solver::detail
