// WLS shape functions reproduce polynomials of their basis exactly.
#include "mfp/solver/shape_functions.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <random>
#include <utility>

namespace mfp::solver {
namespace {

using core::Metric2;
using core::Vec2;

struct Poly {
  // u = sum c_k x^a_k y^b_k over the monomials up to degree 6, in the wls_fit order (degree
  // by degree, x^d, x^(d-1) y, ..., y^d).
  double c[kMaxBasisSize];
  static std::pair<int, int> exponents(int k) {
    int d = 0;
    while ((d + 1) * (d + 2) / 2 <= k) ++d;
    const int i = k - d * (d + 1) / 2;
    return {d - i, i};
  }
  // d^(dx + dy) u / dx^dx dy^dy at p.
  double derivative(int dx, int dy, const Vec2& p) const {
    double sum = 0.0;
    for (int k = 0; k < kMaxBasisSize; ++k) {
      const auto [a, b] = exponents(k);
      if (a < dx || b < dy) continue;
      double f = c[k];
      for (int q = 0; q < dx; ++q) f *= a - q;
      for (int q = 0; q < dy; ++q) f *= b - q;
      sum += f * std::pow(p.x(), a - dx) * std::pow(p.y(), b - dy);
    }
    return sum;
  }
  double operator()(const Vec2& p) const { return derivative(0, 0, p); }
  double d(int which, const Vec2& p) const {
    switch (which) {
      case kValue:
        return derivative(0, 0, p);
      case kDx:
        return derivative(1, 0, p);
      case kDy:
        return derivative(0, 1, p);
      case kDxx:
        return derivative(2, 0, p);
      case kDxy:
        return derivative(1, 1, p);
      case kDyy:
        return derivative(0, 2, p);
    }
    return 0;
  }
};

// A cloud of n points around x0 with spacing h1 along `angle` and h2 across (stretched).
std::vector<Vec2> cloud(std::mt19937& rng, const Vec2& x0, int n, double h1, double h2, double angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec2 e1(std::cos(angle), std::sin(angle)), e2(-std::sin(angle), std::cos(angle));
  std::vector<Vec2> pts{x0};
  while (static_cast<int>(pts.size()) < n) pts.push_back(x0 + 1.8 * (u(rng) * h1 * e1 + u(rng) * h2 * e2));
  return pts;
}

void check(int degree, int basis, double h1, double h2, int n, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double angle = 3.0 * u(rng);
    const Vec2 x0(u(rng), u(rng));
    const auto pts = cloud(rng, x0, n, h1, h2, angle);
    const ShapeWeights w = wls_weights(pts, Metric2::from_spacing(h1, h2, angle), basis);
    ASSERT_TRUE(w.full_rank);
    Poly p{};
    for (int k = 0; k < (degree + 1) * (degree + 2) / 2; ++k) p.c[k] = u(rng);
    for (int d = 0; d < kDerivatives; ++d) {
      double approx = 0.0;
      for (int j = 0; j < n; ++j) approx += w.weights(d, j) * p(pts[j]);
      const double want = p.d(d, x0);
      // Relative to the size of the derivative's scale (1 / h^order).
      const double order = d == 0 ? 0 : (d < 3 ? 1 : 2);
      const double scale = std::pow(std::min(h1, h2), -order) * (1.0 + std::abs(p(x0)));
      EXPECT_NEAR(approx, want, 1e-10 * scale) << "derivative " << d << " trial " << trial;
    }
  }
}

TEST(ShapeFunctions, QuadraticBasisReproducesQuadraticsOnRandomClouds) { check(2, 6, 0.05, 0.05, 12, 1); }
TEST(ShapeFunctions, QuadraticBasisReproducesQuadraticsOnGradedClouds) { check(2, 6, 0.002, 0.002, 10, 2); }
TEST(ShapeFunctions, QuadraticBasisReproducesQuadraticsOnStretchedClouds) { check(2, 6, 0.04, 0.002, 12, 3); }
TEST(ShapeFunctions, CubicBasisReproducesCubics) { check(3, 10, 0.05, 0.05, 20, 4); }
TEST(ShapeFunctions, CubicBasisReproducesCubicsOnStretchedClouds) { check(3, 10, 0.05, 0.0025, 20, 5); }
// The quartic basis of the estimate's operator (adapt.estimate_basis: quartic).
TEST(ShapeFunctions, QuarticBasisReproducesQuartics) { check(4, 15, 0.05, 0.05, 30, 6); }
TEST(ShapeFunctions, QuarticBasisReproducesQuarticsOnStretchedClouds) { check(4, 15, 0.05, 0.0025, 50, 7); }
// The quintic basis (the estimate's operator for a quartic solve).
TEST(ShapeFunctions, QuinticBasisReproducesQuintics) { check(5, 21, 0.05, 0.05, 45, 12); }
TEST(ShapeFunctions, QuinticBasisReproducesQuinticsOnStretchedClouds) { check(5, 21, 0.05, 0.0025, 60, 13); }
// The sextic basis (the estimate's operator for a quartic or quintic solve).
TEST(ShapeFunctions, SexticBasisReproducesSextics) { check(6, 28, 0.05, 0.05, 60, 14); }

// Node weights (the estimate's areas, SolverOptions::area_weights) keep the fit exact on its
// basis; all ones give the plain fit.
TEST(ShapeFunctions, NodeWeightsKeepTheQuarticFitExactAndOnesChangeNothing) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 5.0);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec2 x0(u(rng), u(rng));
    const auto pts = cloud(rng, x0, 50, 0.05, 0.05, 0.0);
    std::vector<double> areas(pts.size()), ones(pts.size(), 1.0);
    for (double& a : areas) a = pos(rng);
    const Metric2 m = Metric2::from_spacing(0.05, 0.05, 0.0);
    const ShapeWeights w = wls_weights(pts, m, 15, 0.3, 0.0, areas);
    const ShapeWeights plain = wls_weights(pts, m, 15, 0.3), unit = wls_weights(pts, m, 15, 0.3, 0.0, ones);
    ASSERT_TRUE(w.full_rank && plain.full_rank && unit.full_rank);
    EXPECT_EQ(unit.weights, plain.weights);
    EXPECT_GT((w.weights - plain.weights).norm(), 1e-6 * plain.weights.norm());
    Poly p{};
    for (int k = 0; k < 15; ++k) p.c[k] = u(rng);  // a quartic
    for (int d = 0; d < kDerivatives; ++d) {
      double approx = 0.0;
      for (std::size_t j = 0; j < pts.size(); ++j) approx += w.weights(d, static_cast<int>(j)) * p(pts[j]);
      const double order = d == 0 ? 0 : (d < 3 ? 1 : 2);
      EXPECT_NEAR(approx, p.d(d, x0), 1e-10 * std::pow(0.05, -order) * (1.0 + std::abs(p(x0)))) << "derivative " << d;
    }
  }
}

// The condition number is the 2-norm one of B = W^(1/2) P (header formula), as a singular
// value decomposition of B gives it, and the coefficients are B's pseudo-inverse times W^(1/2),
// on nearly degenerate stencils too (points near a line: conditions from 40 to 3e7).
TEST(ShapeFunctions, ConditionAndCoefficientsAreThoseOfTheSingularValueDecomposition) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int m = trial % 3 == 0 ? 6 : (trial % 3 == 1 ? 10 : 15);
    const int n = m == 6 ? 12 : (m == 10 ? 20 : 40);
    const double flat = std::pow(10.0, -0.5 * (trial % 4));  // 1 down to 0.03: near a line
    const double width = trial % 2 == 0 ? 0.15 : 0.5;
    std::vector<Vec2> pts{Vec2(0.3, -0.2)};
    while (static_cast<int>(pts.size()) < n) pts.push_back(pts[0] + 0.05 * Vec2(u(rng), flat * u(rng)));
    const Metric2 metric = Metric2::isotropic(0.05);
    const WlsFit fit = wls_fit(pts, metric, m, width);
    // B as the header defines it.
    const Eigen::Matrix2d L = metric.sqrt().matrix();
    double dmax = 0.0;
    for (const Vec2& p : pts) dmax = std::max(dmax, (L * (p - pts[0])).norm());
    const double dm = 1.5 * dmax, c = width * dm, tail = std::exp(-(dm / c) * (dm / c));
    Eigen::MatrixXd B(n, m);
    Eigen::VectorXd sqrt_w(n);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d xi = L * (pts[j] - pts[0]);
      const double x = xi.x(), y = xi.y(), d = xi.norm();
      sqrt_w(j) = std::sqrt((std::exp(-(d / c) * (d / c)) - tail) / (1.0 - tail));
      const double row[15] = {1,
                              x,
                              y,
                              x * x,
                              x * y,
                              y * y,
                              x * x * x,
                              x * x * y,
                              x * y * y,
                              y * y * y,
                              x * x * x * x,
                              x * x * x * y,
                              x * x * y * y,
                              x * y * y * y,
                              y * y * y * y};
      for (int k = 0; k < m; ++k) B(j, k) = sqrt_w(j) * row[k];
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const auto& s = svd.singularValues();
    const double condition = s(0) / s(m - 1);
    ASSERT_TRUE(fit.full_rank) << "trial " << trial << " condition " << condition;
    EXPECT_NEAR(fit.condition, condition, 1e-8 * condition) << "trial " << trial;
    const Eigen::MatrixXd coefficients = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose() * sqrt_w.asDiagonal();
    const double size = coefficients.cwiseAbs().maxCoeff();
    EXPECT_LT((fit.coefficients - coefficients).cwiseAbs().maxCoeff(), 1e-15 * condition * size) << "trial " << trial;
  }
}

// With `enough`, a fit whose bound ||R||_F ||R^-1||_F is at most enough holds that bound
// (never below the exact condition, within a small multiple of it) and the same
// coefficients; above enough it holds the exact condition, as without it.
TEST(ShapeFunctions, TheConditionsBoundIsAboveItAndTakenOnlyUpToEnough) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int bounded = 0, exact = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int m = trial % 2 == 0 ? 6 : 10;
    const int n = m == 6 ? 12 : 20;
    const double flat = std::pow(10.0, -0.5 * (trial % 5));
    std::vector<Vec2> pts{Vec2(0.1, 0.4)};
    while (static_cast<int>(pts.size()) < n) pts.push_back(pts[0] + 0.05 * Vec2(u(rng), flat * u(rng)));
    const Metric2 metric = Metric2::isotropic(0.05);
    const WlsFit plain = wls_fit(pts, metric, m, 0.3);
    ASSERT_TRUE(plain.full_rank);
    EXPECT_FALSE(plain.condition_bounded);
    const double enough = 1e3;
    const WlsFit fit = wls_fit(pts, metric, m, 0.3, enough);
    EXPECT_EQ(fit.coefficients, plain.coefficients) << "trial " << trial;
    if (fit.condition_bounded) {
      ++bounded;
      EXPECT_LE(fit.condition, enough);
      EXPECT_GT(fit.condition, plain.condition) << "trial " << trial;
      EXPECT_LT(fit.condition, m * plain.condition) << "trial " << trial;
    } else {
      ++exact;
      EXPECT_EQ(fit.condition, plain.condition) << "trial " << trial;
    }
  }
  EXPECT_GT(bounded, 5);
  EXPECT_GT(exact, 5);
}

TEST(ShapeFunctions, CollinearStencilIsRankDeficient) {
  std::vector<Vec2> pts;
  for (int j = 0; j < 10; ++j) pts.emplace_back(0.1 * j, 0.0);
  EXPECT_FALSE(wls_weights(pts, Metric2::isotropic(0.1), 6).full_rank);
}

}  // namespace
}  // namespace mfp::solver
