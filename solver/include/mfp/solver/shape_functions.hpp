// Fixed weighted least-squares shape functions of the finite point method (E. Onate,
// S. Idelsohn, O. C. Zienkiewicz, R. L. Taylor, "A finite point method in computational
// mechanics. Applications to convective transport and fluid flow", IJNME 39, 1996).
//
// Around a node x0 with metric M, the stencil nodes are mapped to xi = M^(1/2) (x - x0), so
// that a stretched cloud is isotropic in xi. A polynomial basis p(xi) (quadratic, m = 6, or
// cubic, m = 10) is fitted to nodal values in the weighted least-squares sense with the
// normalised Gaussian weight of Onate et al.:
//   w(d) = (exp(-(d/c)^2) - exp(-(dm/c)^2)) / (1 - exp(-(dm/c)^2)),  dm = 1.5 max |xi_j|, c = width dm.
// The fit is solved through a QR factorisation of W^(1/2) P (Gram-Schmidt with a second
// pass; never the normal equations); the condition number sigma_max / sigma_min is that of R,
// from the largest eigenvalues of R^T R and R^-1 R^-T (docs/solver.md). The result is, for each of
// u, u_x, u_y, u_xx, u_xy, u_yy at x0, one weight per stencil node: D u(x0) ~ sum_j w_j u_j.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/types.hpp"
#include "mfp/solver/options.hpp"

#include <Eigen/Core>

#include <cmath>

#include <vector>

namespace mfp::solver {

enum Derivative { kValue = 0, kDx = 1, kDy = 2, kDxx = 3, kDxy = 4, kDyy = 5, kDerivatives = 6 };

struct ShapeWeights {
  // weights(d, j): weight of stencil node j in derivative d at the centre.
  Eigen::Matrix<double, kDerivatives, Eigen::Dynamic> weights;
  double condition = 0.0;  // sigma_max / sigma_min of the scaled, weighted basis matrix
  // condition holds only an upper bound of it, at most the caller's `enough` (WlsFit).
  bool condition_bounded = false;
  bool full_rank = false;
};

// points[0] is the centre. basis_size is 6 (quadratic) or 10 (cubic). `enough`: WlsFit.
ShapeWeights wls_weights(const std::vector<core::Vec2>& points, const core::Metric2& metric, int basis_size, double width = 0.15,
                         double enough = 0.0, const std::vector<double>& node_weights = {});

// The fit behind wls_weights, for any basis up to sextic: coefficients(k, j) is the weight
// of node j in the k-th coefficient of the polynomial in xi = L (x - x0), L = M^(1/2), the
// basis in the order 1, x, y, x^2, xy, y^2, x^3, x^2 y, x y^2, y^3, x^4, x^3 y, x^2 y^2,
// x y^3, y^4, x^5, x^4 y, ..., y^5, x^6, ..., y^6 (basis_size 6, 10, 15, 21 or 28). The recovery of
// derivatives for adaptation uses it.
struct WlsFit {
  Eigen::MatrixXd coefficients;  // basis_size x stencil size (empty when not full rank)
  Eigen::Matrix2d L;             // M^(1/2)
  // The 2-norm condition sigma_max / sigma_min of W^(1/2) P. When the cheap upper bound
  // ||R||_F ||R^-1||_F (R of the QR factorisation) is at most `enough`, that bound is what
  // condition holds (condition_bounded): a caller that only asks whether the condition is
  // below `enough` needs no more, and the exact value costs two eigenvalue problems.
  double condition = 0.0;
  bool condition_bounded = false;
  bool full_rank = false;
};
// The normalised Gaussian weight of the fits at distance d (in xi) from the centre, for a
// stencil whose farthest node is at dmax: dm = 1.5 dmax, c = width dm.
class FitWeight {
 public:
  FitWeight(double dmax, double width) {
    const double dm = 1.5 * dmax;
    c_ = width * dm;
    tail_ = std::exp(-(dm / c_) * (dm / c_));
  }
  double operator()(double d) const { return (std::exp(-(d / c_) * (d / c_)) - tail_) / (1.0 - tail_); }

 private:
  double c_ = 0.0, tail_ = 0.0;
};
// The first m monomials of the basis in xi at (x, y), in the order above.
void monomials(double x, double y, int m, double (&row)[kMaxBasisSize]);
// The weights of u, u_x, ..., u_yy at the centre (in x) from a fit's coefficient weights
// (rows 0..5: 1, x, y, x^2, xy, y^2 in xi = L (x - x0)).
Eigen::Matrix<double, kDerivatives, Eigen::Dynamic> centre_derivatives(const Eigen::MatrixXd& coefficients, const Eigen::Matrix2d& L);
// node_weights: factors of the nodes' weights (empty: none).
WlsFit wls_fit(const std::vector<core::Vec2>& points, const core::Metric2& metric, int basis_size, double width, double enough = 0.0,
               const std::vector<double>& node_weights = {});

}  // namespace mfp::solver
