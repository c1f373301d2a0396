// Support surfaces r(u, v) of the paper's section 2: every generator step runs in the
// parametric space of a surface, with the surface metric M = J^T M3D J, J = [r_u r_v]
// (docs/algorithm.md, sections 1 and 9).
//   NurbsSurface      rational tensor-product B-spline of any degrees (The NURBS Book, A4.4)
//   PlaneSurface      r = o + u a + v b                       (u, v in [0, 1])
//   BilinearSurface   the bilinear patch through four corners (u, v in [0, 1])
//   CylinderSurface   angle and height from u and v           (u, v in [0, 1])
//   SphereSurface     longitude and latitude from u and v     (u, v in [0, 1])
//   RevolutionSurface a NURBS profile (radius, height) swept about an axis
//   PoleMap           the secondary map of section 9 over a surface with one collapsed side
// The convenience types evaluate their closed forms exactly.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/core/types.hpp"
#include "mfp/generator/geometry/nurbs_curve.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mfp::generator {

using core::Vec3;

// Position and first derivatives at a parameter point.
struct SurfaceFrame {
  Vec3 r = Vec3::Zero();
  Vec3 ru = Vec3::Zero();
  Vec3 rv = Vec3::Zero();
  Eigen::Matrix<double, 3, 2> jacobian() const {
    Eigen::Matrix<double, 3, 2> j;
    j << ru, rv;
    return j;
  }
};

class Surface {
 public:
  virtual ~Surface() = default;
  virtual SurfaceFrame frame(const Vec2& uv) const = 0;
  Vec3 point(const Vec2& uv) const { return frame(uv).r; }
  // The rectangle of parameters the surface is defined on.
  virtual core::Box2 parameter_box() const = 0;
};

// The surface metric J^T M3 J of a 3D metric (the paper's Eq. 3).
core::Metric2 pull_back(const core::Matrix3& m3, const SurfaceFrame& f);

class NurbsSurface final : public Surface {
 public:
  // points[j][i] = P_ij (i along u, j along v), weights likewise; throws
  // std::invalid_argument with a one-line reason when the data do not fit.
  NurbsSurface(int degree_u, int degree_v, std::vector<std::vector<Vec3>> points, std::vector<std::vector<double>> weights,
               std::vector<double> knots_u, std::vector<double> knots_v);
  // Empty when the data define a surface, else why not (the text names "knots_u",
  // "knots_v", "weights", "points" or "degree").
  static std::string check(int degree_u, int degree_v, const std::vector<std::vector<Vec3>>& points,
                           const std::vector<std::vector<double>>& weights, const std::vector<double>& knots_u,
                           const std::vector<double>& knots_v);
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  int pu_, pv_;
  std::vector<std::vector<Vec3>> points_;
  std::vector<std::vector<double>> weights_;
  std::vector<double> ku_, kv_;
};

class PlaneSurface final : public Surface {
 public:
  PlaneSurface(const Vec3& origin, const Vec3& a, const Vec3& b) : o_(origin), a_(a), b_(b) {}
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  Vec3 o_, a_, b_;
};

class BilinearSurface final : public Surface {
 public:
  // Corners at (u, v) = (0, 0), (1, 0), (1, 1), (0, 1).
  BilinearSurface(const Vec3& p00, const Vec3& p10, const Vec3& p11, const Vec3& p01) : p00_(p00), p10_(p10), p11_(p11), p01_(p01) {}
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  Vec3 p00_, p10_, p11_, p01_;
};

// An orthonormal frame for the rotational surfaces: e3 along the axis, e1 the reference
// direction made orthogonal to it, e2 = e3 x e1.
struct AxisFrame {
  Vec3 center = Vec3::Zero();
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY(), e3 = Vec3::UnitZ();
  // Throws std::invalid_argument when axis is zero or reference is parallel to it.
  static AxisFrame make(const Vec3& center, const Vec3& axis, const Vec3& reference);
};

// r = c + R (cos phi e1 + sin phi e2) + h e3, phi = phi0 + u (phi1 - phi0), h = h0 + v (h1 - h0).
class CylinderSurface final : public Surface {
 public:
  CylinderSurface(const AxisFrame& frame, double radius, double phi0, double phi1, double h0, double h1)
      : f_(frame), radius_(radius), phi0_(phi0), phi1_(phi1), h0_(h0), h1_(h1) {}
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  AxisFrame f_;
  double radius_, phi0_, phi1_, h0_, h1_;
};

// r = c + R (cos lat cos lon e1 + cos lat sin lon e2 + sin lat e3),
// lon = lon0 + u (lon1 - lon0), lat = lat0 + v (lat1 - lat0) (radians).
class SphereSurface final : public Surface {
 public:
  SphereSurface(const AxisFrame& frame, double radius, double lon0, double lon1, double lat0, double lat1)
      : f_(frame), radius_(radius), lon0_(lon0), lon1_(lon1), lat0_(lat0), lat1_(lat1) {}
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  AxisFrame f_;
  double radius_, lon0_, lon1_, lat0_, lat1_;
};

// A profile curve (rho(t), h(t)) swept about the axis: r = c + rho (cos phi e1 + sin phi e2)
// + h e3, phi = phi0 + u (phi1 - phi0), t = t_min + v (t_max - t_min).
class RevolutionSurface final : public Surface {
 public:
  RevolutionSurface(const AxisFrame& frame, NurbsCurve profile, double phi0, double phi1)
      : f_(frame), profile_(std::move(profile)), phi0_(phi0), phi1_(phi1) {}
  SurfaceFrame frame(const Vec2& uv) const override;
  core::Box2 parameter_box() const override;

 private:
  AxisFrame f_;
  NurbsCurve profile_;
  double phi0_, phi1_;
};

// The side of a parameter rectangle.
enum class Side { UMin, UMax, VMin, VMax };
const char* to_string(Side side);

// The secondary map of docs/algorithm.md, section 9 for a surface whose side `pole` collapses
// to one point: generation coordinates (s, t) in the triangle (0,0), (1,0), (0.5,1) map
// to a = (s - t/2) / (1 - t), b = t on the unit square, b = 1 being the pole side, and
// (a, b) to the base parameters (u, v). The collapsed side becomes the apex (0.5, 1).
class PoleMap final : public Surface {
 public:
  PoleMap(std::shared_ptr<const Surface> base, Side pole);
  SurfaceFrame frame(const Vec2& st) const override;
  core::Box2 parameter_box() const override { return core::Box2{Vec2(0.0, 0.0), Vec2(1.0, 1.0)}; }
  // Base parameters (u, v) of a generation point (s, t); the apex maps to the middle of
  // the pole side.
  Vec2 to_base(const Vec2& st) const;
  // Generation coordinates (s, t) of base parameters (u, v).
  Vec2 from_base(const Vec2& uv) const;
  // The exact image in (s, t) of the straight segment from uv0 to uv1 in (u, v): the map
  // is bilinear, so the image is a quadratic (a Bezier of degree 2).
  NurbsCurve line_image(const Vec2& uv0, const Vec2& uv1) const;
  // d(u, v) / d(s, t) at (s, t) (t < 1).
  Eigen::Matrix2d jacobian(const Vec2& st) const;
  // The generation-space end points of a base side (Side != pole): the side opposite the
  // pole is the triangle's base, the other two its slanted sides (apex last).
  std::pair<Vec2, Vec2> side_in_triangle(Side side) const;
  const Surface& base() const { return *base_; }
  Side pole() const { return pole_; }

 private:
  std::shared_ptr<const Surface> base_;
  Side pole_;
};

// The pulled-back metric field of one surface: M(uv) = J^T M3(r(uv)) J.
class SurfaceMetricField final : public core::MetricField {
 public:
  SurfaceMetricField(std::shared_ptr<const Surface> surface, std::shared_ptr<const core::MetricField3> field)
      : surface_(std::move(surface)), field_(std::move(field)) {}
  core::Metric2 at(const Vec2& uv) const override;
  // Surfaces evaluate without shared state; the 3D field decides.
  bool thread_safe() const override { return field_->thread_safe(); }

 private:
  std::shared_ptr<const Surface> surface_;
  std::shared_ptr<const core::MetricField3> field_;
};

}  // namespace mfp::generator
