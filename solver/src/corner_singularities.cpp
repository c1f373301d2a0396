#include "corner_singularities.hpp"

#include "mfp/core/error.hpp"

#include <Eigen/QR>

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <string>

namespace mfp::solver::detail {

namespace {
constexpr double kPi = std::numbers::pi;
double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

std::vector<SingularCorner> singular_corners(const core::PointCloud& cloud, const std::vector<EdgeCondition>& condition) {
  const std::size_t n = cloud.size();
  std::vector<int> into(n, -1), out_of(n, -1), count_in(n, 0), count_out(n, 0);
  for (const auto& s : cloud.segments) {
    out_of[static_cast<std::size_t>(s[0])] = s[1];
    ++count_out[static_cast<std::size_t>(s[0])];
    into[static_cast<std::size_t>(s[1])] = s[0];
    ++count_in[static_cast<std::size_t>(s[1])];
  }
  const auto edge_condition = [&](int curve) {
    return curve >= 0 && static_cast<std::size_t>(curve) < condition.size() ? condition[static_cast<std::size_t>(curve)]
                                                                            : EdgeCondition::None;
  };
  std::vector<SingularCorner> out;
  for (std::size_t c = 0; c < n; ++c) {
    if (cloud.kind[c] != core::NodeKind::Control || count_in[c] != 1 || count_out[c] != 1) continue;
    const core::Vec2 at = cloud.uv[c];
    const core::Vec2 to_b = cloud.uv[static_cast<std::size_t>(out_of[c])] - at, to_a = cloud.uv[static_cast<std::size_t>(into[c])] - at;
    if (!(to_b.norm() > 0.0) || !(to_a.norm() > 0.0)) continue;
    SingularCorner k;
    k.at = at;
    k.first = to_b.normalized();
    const core::Vec2 second = to_a.normalized();
    double omega = std::atan2(cross(k.first, second), k.first.dot(second));
    if (omega <= 1e-9) omega += 2.0 * kPi;
    k.omega = omega;
    // The edge theta = 0 leaves the corner (the curve after it), theta = omega arrives.
    const EdgeCondition c0 = edge_condition(cloud.curve[c]), c1 = edge_condition(cloud.curve_prev[c]);
    if (c0 == EdgeCondition::None || c1 == EdgeCondition::None) continue;
    const bool crack = omega > 2.0 * kPi - 1e-6;
    if (crack && (c0 != EdgeCondition::Dirichlet || c1 != EdgeCondition::Dirichlet)) continue;
    k.lambda = (c0 == c1 ? kPi : 0.5 * kPi) / omega;
    k.sine = c0 == EdgeCondition::Dirichlet;
    if (k.lambda >= 2.0 - 1e-9 || std::abs(k.lambda - std::round(k.lambda)) < 1e-6) continue;
    // The next control node either way along the loop.
    double nearest = INFINITY;
    for (const std::vector<int>* next : {&out_of, &into}) {
      int j = (*next)[c];
      for (std::size_t step = 0; step < n && j >= 0; ++step) {
        if (cloud.kind[static_cast<std::size_t>(j)] == core::NodeKind::Control) {
          if (static_cast<std::size_t>(j) != c) nearest = std::min(nearest, (cloud.uv[static_cast<std::size_t>(j)] - at).norm());
          break;
        }
        j = (*next)[static_cast<std::size_t>(j)];
      }
    }
    if (!std::isfinite(nearest) || !(nearest > 0.0)) continue;
    k.radius = nearest;
    k.node = static_cast<int>(c);
    out.push_back(k);
  }
  return out;
}

namespace {
// r and theta of p about the corner, theta on the branch of singular_function.
std::pair<double, double> polar_about(const SingularCorner& corner, const core::Vec2& p) {
  const core::Vec2 q = p - corner.at;
  double theta = std::atan2(cross(corner.first, q), corner.first.dot(q));
  if (theta < -0.5 * (2.0 * kPi - corner.omega)) theta += 2.0 * kPi;
  return {q.norm(), theta};
}
}  // namespace

std::array<double, 6> singular_function(const SingularCorner& corner, const core::Vec2& p) {
  const auto [r, theta] = polar_about(corner, p);
  if (!(r > 0.0)) return {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double lam = corner.lambda;
  using C = std::complex<double>;
  // f(z) = z'^lam, z' = e^(-i phi) (z - corner); f' and f'' in z = x + i y.
  const C rot(corner.first.x(), -corner.first.y());
  const C f = std::polar(std::pow(r, lam), lam * theta);
  const C f1 = lam * std::polar(std::pow(r, lam - 1.0), (lam - 1.0) * theta) * rot;
  const C f2 = lam * (lam - 1.0) * std::polar(std::pow(r, lam - 2.0), (lam - 2.0) * theta) * rot * rot;
  if (corner.sine) return {f.imag(), f1.imag(), f1.real(), f2.imag(), f2.real(), -f2.imag()};
  return {f.real(), f1.real(), -f1.imag(), f2.real(), -f2.imag(), -f2.real()};
}

double singular_remainder(const SingularCorner& corner, const core::Vec2& centre, const core::Vec2& p, int degree) {
  using C = std::complex<double>;
  const auto [rc, thc] = polar_about(corner, centre);
  auto [rp, thp] = polar_about(corner, p);
  // A point outside the corner's sector (a flux node's ghost) takes the branch continued
  // from the centre: a ghost next to the corner can fall on the cut itself (the L-shape's
  // first flux node's ghost at theta = -pi/4).
  if (thp < 0.0 || thp > corner.omega)
    for (double shifted : {thp - 2.0 * kPi, thp + 2.0 * kPi})
      if (std::abs(shifted - thc) < std::abs(thp - thc)) thp = shifted;
  const double lam = corner.lambda;
  const C rot(corner.first.x(), -corner.first.y());
  const C wc = rot * C(centre.x() - corner.at.x(), centre.y() - corner.at.y());
  const C t = rot * C(p.x() - centre.x(), p.y() - centre.y()) / wc;
  const C fc = std::polar(std::pow(rc, lam), lam * thc);
  // f(p) = f(c) (1 + t)^lam on the branch through c: the binomial series, whose terms past
  // `degree` are the remainder (summed directly, so no cancellation near the centre); far
  // from it, or across the branch's sheets (the faces of a slit), f(p) less the terms.
  C sum(0.0, 0.0), term(1.0, 0.0);
  const bool series = std::abs(t) < 0.5 && std::abs(thp - thc) < 0.5 * kPi;
  for (int k = 0; k <= degree; ++k) {
    if (!series) sum += term;
    term *= t * ((lam - k) / (k + 1));
  }
  C rem;
  if (series) {
    for (int k = degree + 1; k < degree + 200; ++k) {
      sum += term;
      if (std::abs(term) <= 1e-17 * std::abs(sum)) break;
      term *= t * ((lam - k) / (k + 1));
    }
    rem = fc * sum;
  } else {
    rem = std::polar(std::pow(rp, lam), lam * thp) - fc * sum;
  }
  return corner.sine ? rem.imag() : rem.real();
}

namespace {
// The weighted least-squares fit over the points of the basis's m monomials in
// xi = M^(1/2) (x - x0) plus the columns of S (each scaled here to a largest value of 1),
// with wls_weights' Gaussian weight of width `width` and the node weights: the map from the
// nodes' values to the coefficients, (m + k) x n, the extra columns' coefficients per unit
// of their scaled values; none when rank deficient or not finite.
std::optional<Eigen::MatrixXd> fit_with_columns(const std::vector<core::Vec2>& points, const Eigen::Matrix2d& L, int m, double width,
                                                const std::vector<double>& node_weights, Eigen::MatrixXd S) {
  const int n = static_cast<int>(points.size()), k = static_cast<int>(S.cols());
  if (n < m + k) return std::nullopt;
  for (int q = 0; q < k; ++q) {
    const double largest = S.col(q).cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return std::nullopt;
    S.col(q) /= largest;
  }
  std::vector<Eigen::Vector2d> xi(static_cast<std::size_t>(n));
  double dmax = 0.0;
  for (int j = 0; j < n; ++j) {
    xi[static_cast<std::size_t>(j)] = L * (points[static_cast<std::size_t>(j)] - points[0]);
    dmax = std::max(dmax, xi[static_cast<std::size_t>(j)].norm());
  }
  const FitWeight weight(dmax, width);
  Eigen::MatrixXd B(n, m + k);
  Eigen::VectorXd sqrt_w(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d& x = xi[static_cast<std::size_t>(j)];
    double wj = weight(x.norm());
    if (!node_weights.empty()) wj *= node_weights[static_cast<std::size_t>(j)];
    sqrt_w(j) = std::sqrt(wj);
    double row[kMaxBasisSize];
    monomials(x.x(), x.y(), m, row);
    for (int a = 0; a < m; ++a) B(j, a) = sqrt_w(j) * row[a];
    for (int q = 0; q < k; ++q) B(j, m + q) = sqrt_w(j) * S(j, q);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(B);
  qr.setThreshold(1e-12);
  if (qr.rank() < m + k) return std::nullopt;
  Eigen::MatrixXd coefficients = qr.solve(Eigen::MatrixXd(sqrt_w.asDiagonal()));
  if (!coefficients.allFinite()) return std::nullopt;
  return coefficients;
}
}  // namespace

bool enrich_weights(ShapeWeights& w, const std::vector<core::Vec2>& points, const core::Metric2& metric, int m, double width,
                    const std::vector<double>& node_weights, const std::vector<const SingularCorner*>& corners) {
  const int n = static_cast<int>(points.size()), k = static_cast<int>(corners.size());
  if (k == 0) return false;
  // The corners' functions at the nodes less their Taylor polynomials of the basis's degree
  // at the centre (the same span with the monomials, but computed without cancellation where
  // the function is nearly a polynomial on the stencil, and with no value or derivative at
  // the centre).
  // The degree d of a complete basis of m = (d + 1)(d + 2) / 2 monomials.
  const int degree = static_cast<int>(std::lround((std::sqrt(8.0 * m + 1.0) - 3.0) / 2.0));
  MFP_CHECK((degree + 1) * (degree + 2) / 2 == m, "enrich_weights: " + std::to_string(m) + " monomials are no complete basis");
  Eigen::MatrixXd S(n, k);
  for (int q = 0; q < k; ++q)
    for (int j = 0; j < n; ++j)
      S(j, q) = singular_remainder(*corners[static_cast<std::size_t>(q)], points[0], points[static_cast<std::size_t>(j)], degree);
  const Eigen::Matrix2d L = metric.sqrt().matrix();
  const std::optional<Eigen::MatrixXd> coefficients = fit_with_columns(points, L, m, width, node_weights, std::move(S));
  if (!coefficients) return false;
  // The derivatives at the centre are the polynomial's (the remainders have none there).
  Eigen::Matrix<double, kDerivatives, Eigen::Dynamic> out = centre_derivatives(coefficients->topRows(m), L);
  if (!out.allFinite()) return false;
  w.weights = std::move(out);
  return true;
}

bool corner_value_weights(ShapeWeights& w, const std::vector<core::Vec2>& points, const core::Metric2& metric, int m, double width,
                          const SingularCorner& corner) {
  const int n = static_cast<int>(points.size());
  if (n < m + 2) return false;
  Eigen::MatrixXd S(n, 1);
  for (int j = 0; j < n; ++j) S(j, 0) = singular_function(corner, points[static_cast<std::size_t>(j)])[0];
  const std::optional<Eigen::MatrixXd> coefficients = fit_with_columns(points, metric.sqrt().matrix(), m, width, {}, std::move(S));
  if (!coefficients) return false;
  // The fit's value at the corner is its constant term (every other basis function is 0 there).
  w.weights = Eigen::Matrix<double, kDerivatives, Eigen::Dynamic>::Zero(kDerivatives, n);
  w.weights.row(kValue) = coefficients->row(0);
  w.full_rank = true;
  w.condition = 1.0;
  return true;
}

}  // namespace mfp::solver::detail
