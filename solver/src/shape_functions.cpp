#include "mfp/solver/shape_functions.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfp::solver {

namespace {

using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxBasisSize, kMaxBasisSize>;

// The largest eigenvalue of a symmetric matrix: Householder tridiagonalisation, then
// Newton's method on the characteristic polynomial of the tridiagonal matrix T (its
// three-term recurrence, T scaled by its Gershgorin bound), started at that bound. Every root
// of the polynomial is real, so from above the iterates fall monotonically to the largest;
// they stop when a step no longer falls by more than 4 eps. Only that eigenvalue, to
// working precision.
template <typename Matrix>
double largest_eigenvalue(const Matrix& g) {
  const Eigen::Tridiagonalization<Matrix> t(g);
  const auto d = t.diagonal();
  const auto e = t.subDiagonal();
  const int m = static_cast<int>(d.size());
  double bound = 0.0;
  for (int i = 0; i < m; ++i) bound = std::max(bound, d(i) + (i > 0 ? std::abs(e(i - 1)) : 0.0) + (i + 1 < m ? std::abs(e(i)) : 0.0));
  if (!(bound > 0.0)) return 0.0;
  const double eps = std::numeric_limits<double>::epsilon();
  double x = 1.0;  // in units of the bound
  for (int iteration = 0; iteration < 200; ++iteration) {
    // p_k = (d_k - x) p_(k-1) - e_(k-1)^2 p_(k-2) and its derivative.
    double p0 = 1.0, p1 = d(0) / bound - x, q0 = 0.0, q1 = -1.0;
    for (int k = 1; k < m; ++k) {
      const double dk = d(k) / bound - x, ek = e(k - 1) / bound;
      const double p2 = dk * p1 - ek * ek * p0, q2 = -p1 + dk * q1 - ek * ek * q0;
      p0 = p1;
      p1 = p2;
      q0 = q1;
      q1 = q2;
    }
    if (p1 == 0.0 || q1 == 0.0) break;
    const double next = x - p1 / q1;
    if (!(next < x - 4.0 * eps * x)) break;
    x = next;
  }
  return x * bound;
}

// sigma_max / sigma_min of the upper triangular R: sigma_max^2 is the largest eigenvalue of
// R^T R, sigma_min^-2 the largest of R^-1 R^-T (each accurate to working precision, where
// the smallest eigenvalue of R^T R would not be). Fixed sizes for the solver's bases.
template <typename Matrix>
double condition_in(const Small& r, const Small& r_inverse) {
  const Matrix R = r, Ri = r_inverse;
  return std::sqrt(largest_eigenvalue<Matrix>(R.transpose() * R) * largest_eigenvalue<Matrix>(Ri * Ri.transpose()));
}

double condition_of(const Small& r, const Small& r_inverse) {
  switch (r.rows()) {
    case 6:
      return condition_in<Eigen::Matrix<double, 6, 6>>(r, r_inverse);
    case 10:
      return condition_in<Eigen::Matrix<double, 10, 10>>(r, r_inverse);
    case 15:
      return condition_in<Eigen::Matrix<double, 15, 15>>(r, r_inverse);
    case 21:
      return condition_in<Eigen::Matrix<double, 21, 21>>(r, r_inverse);
    case 28:
      return condition_in<Eigen::Matrix<double, 28, 28>>(r, r_inverse);
    default:
      return condition_in<Small>(r, r_inverse);
  }
}

}  // namespace

WlsFit wls_fit(const std::vector<core::Vec2>& points, const core::Metric2& metric, int m, double width, double enough,
               const std::vector<double>& node_weights) {
  const int n = static_cast<int>(points.size());
  const Eigen::Matrix2d L = metric.sqrt().matrix();
  WlsFit out;
  out.L = L;
  out.condition = INFINITY;
  if (n < m) return out;
  // The scaled, weighted basis matrix B = W^(1/2) P, n x m by rows (row j: node j), in a
  // buffer each thread keeps (no allocation per fit).
  thread_local std::vector<double> q, sqrt_w;
  const auto row_of = [m](int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(m); };
  q.resize(row_of(n));
  sqrt_w.resize(static_cast<std::size_t>(n));
  double dmax = 0.0;
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d x = L * (points[j] - points[0]);
    q[row_of(j)] = x.x();
    q[row_of(j) + 1] = x.y();
    dmax = std::max(dmax, x.norm());
  }
  const FitWeight weight(dmax, width);
  for (int j = 0; j < n; ++j) {
    double* bj = q.data() + row_of(j);
    const double x = bj[0], y = bj[1];
    const double d = std::sqrt(x * x + y * y);
    double w = weight(d);
    if (!node_weights.empty()) w *= node_weights[static_cast<std::size_t>(j)];
    sqrt_w[j] = std::sqrt(w);
    double row[kMaxBasisSize];
    monomials(x, y, m, row);
    for (int k = 0; k < m; ++k) bj[k] = sqrt_w[j] * row[k];
  }
  // B = Q R by classical Gram-Schmidt with a second pass (orthogonal Q to working precision
  // for any condition number the solver accepts), Q overwriting B.
  Small R = Small::Zero(m, m);
  double dots[kMaxBasisSize];
  for (int k = 0; k < m; ++k) {
    for (int pass = 0; pass < 2; ++pass) {
      std::fill(dots, dots + k, 0.0);
      for (int j = 0; j < n; ++j) {
        const double* bj = q.data() + row_of(j);
        for (int i = 0; i < k; ++i) dots[i] += bj[i] * bj[k];
      }
      for (int j = 0; j < n; ++j) {
        double* bj = q.data() + row_of(j);
        double sum = 0.0;
        for (int i = 0; i < k; ++i) sum += dots[i] * bj[i];
        bj[k] -= sum;
      }
      for (int i = 0; i < k; ++i) R(i, k) += dots[i];
    }
    double norm2 = 0.0;
    for (int j = 0; j < n; ++j) norm2 += q[row_of(j) + k] * q[row_of(j) + k];
    const double norm = std::sqrt(norm2);
    if (!(norm > 0.0)) return out;  // a column in the span of the others: rank deficient
    R(k, k) = norm;
    for (int j = 0; j < n; ++j) q[row_of(j) + k] /= norm;
  }
  // The singular values of B are those of R.
  Small Rinv = Small::Identity(m, m);
  R.triangularView<Eigen::Upper>().solveInPlace(Rinv);
  // ||R||_2 <= ||R||_F for each factor; the factor 1 + 1e-12 keeps the bound above the
  // exact value as computed (whose rounding is a few eps relative) however close the two are.
  constexpr double kFullRank = 1e13;
  const double bound = R.norm() * Rinv.norm() * (1.0 + 1e-12);
  if (bound <= enough && bound < kFullRank) {
    out.condition = bound;
    out.condition_bounded = true;
  } else {
    out.condition = condition_of(R, Rinv);
  }
  out.full_rank = out.condition < kFullRank;
  if (!out.full_rank) return out;
  // Coefficients a = R^-1 Q^T W^(1/2) u: row k of A is the weight vector of a_k (R^-1 upper
  // triangular).
  out.coefficients.resize(m, n);
  for (int j = 0; j < n; ++j)
    for (int a = 0; a < m; ++a) {
      double sum = 0.0;
      for (int b = a; b < m; ++b) sum += Rinv(a, b) * q[row_of(j) + b];
      out.coefficients(a, j) = sum * sqrt_w[j];
    }
  return out;
}

ShapeWeights wls_weights(const std::vector<core::Vec2>& points, const core::Metric2& metric, int m, double width, double enough,
                         const std::vector<double>& node_weights) {
  const WlsFit fit = wls_fit(points, metric, m, width, enough, node_weights);
  ShapeWeights out;
  out.condition = fit.condition;
  out.condition_bounded = fit.condition_bounded;
  out.full_rank = fit.full_rank;
  if (!out.full_rank) return out;
  out.weights = centre_derivatives(fit.coefficients, fit.L);
  return out;
}

Eigen::Matrix<double, kDerivatives, Eigen::Dynamic> centre_derivatives(const Eigen::MatrixXd& A, const Eigen::Matrix2d& L) {
  // Derivatives at xi = 0 in xi, then in x: grad_x = L grad_xi, H_x = L H_xi L (L symmetric).
  const Eigen::RowVectorXd u = A.row(0), ux = A.row(1), uy = A.row(2);
  const Eigen::RowVectorXd uxx = 2.0 * A.row(3), uxy = A.row(4), uyy = 2.0 * A.row(5);
  Eigen::Matrix<double, kDerivatives, Eigen::Dynamic> out(kDerivatives, A.cols());
  out.row(kValue) = u;
  out.row(kDx) = L(0, 0) * ux + L(1, 0) * uy;
  out.row(kDy) = L(0, 1) * ux + L(1, 1) * uy;
  const double l00 = L(0, 0), l01 = L(0, 1), l11 = L(1, 1);
  // H_x(r, s) = sum_ab L(a, r) H_xi(a, b) L(b, s).
  out.row(kDxx) = l00 * l00 * uxx + 2.0 * l00 * l01 * uxy + l01 * l01 * uyy;
  out.row(kDxy) = l00 * l01 * uxx + (l00 * l11 + l01 * l01) * uxy + l01 * l11 * uyy;
  out.row(kDyy) = l01 * l01 * uxx + 2.0 * l01 * l11 * uxy + l11 * l11 * uyy;
  return out;
}

void monomials(double x, double y, int m, double (&row)[kMaxBasisSize]) {
  // Degree by degree, x^(d - i) y^i as x * ... * x * y * ... * y from the left (the rounding
  // of the written-out products).
  int k = 0;
  for (int d = 0; k < m; ++d)
    for (int i = 0; i <= d && k < m; ++i, ++k) {
      double v = 1.0;
      for (int a = 0; a < d - i; ++a) v *= x;
      for (int b = 0; b < i; ++b) v *= y;
      row[k] = v;
    }
}

}  // namespace mfp::solver
