#include "mfp/io/metric_spec.hpp"

#include "mfp/core/background_csv.hpp"
#include "mfp/core/medit.hpp"

#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace mfp::io {

using core::InputError;
using core::Metric2;

AnalyticMetricField::AnalyticMetricField(Form form, Expression e0, std::optional<Expression> e1, std::optional<Expression> e2)
    : form_(form), e0_(std::move(e0)), e1_(std::move(e1)), e2_(std::move(e2)) {}

std::unique_ptr<AnalyticMetricField> AnalyticMetricField::isotropic(Expression h) {
  return std::unique_ptr<AnalyticMetricField>(new AnalyticMetricField(Form::Isotropic, std::move(h), {}, {}));
}
std::unique_ptr<AnalyticMetricField> AnalyticMetricField::spacing(Expression h1, Expression h2, Expression angle) {
  return std::unique_ptr<AnalyticMetricField>(new AnalyticMetricField(Form::Spacing, std::move(h1), std::move(h2), std::move(angle)));
}
std::unique_ptr<AnalyticMetricField> AnalyticMetricField::tensor(Expression m11, Expression m12, Expression m22) {
  return std::unique_ptr<AnalyticMetricField>(new AnalyticMetricField(Form::Tensor, std::move(m11), std::move(m12), std::move(m22)));
}

namespace {
std::string at_point(const core::Vec2& p) {
  std::ostringstream out;
  out.precision(10);
  out << " at (x, y) = (" << p.x() << ", " << p.y() << ")";
  return out.str();
}
void check_spacing(const Expression& e, double h, const core::Vec2& p) {
  if (!(h > 0.0)) {
    std::ostringstream msg;
    msg << "spacing \"" << e.text() << "\" = " << h << " must be > 0" << at_point(p);
    throw InputError(e.where(), msg.str());
  }
}
}  // namespace

Metric2 AnalyticMetricField::at(const core::Vec2& uv) const {
  const double x = uv.x(), y = uv.y();
  switch (form_) {
    case Form::Isotropic: {
      const double h = e0_(x, y);
      check_spacing(e0_, h, uv);
      const Metric2 m = Metric2::isotropic(h);
      if (!m.is_spd()) throw InputError(e0_.where(), "spacing " + std::to_string(h) + " gives a degenerate metric" + at_point(uv));
      return m;
    }
    case Form::Spacing: {
      const double h1 = e0_(x, y), h2 = (*e1_)(x, y), angle = (*e2_)(x, y);
      check_spacing(e0_, h1, uv);
      check_spacing(*e1_, h2, uv);
      const Metric2 m = Metric2::from_spacing(h1, h2, angle);
      const std::string why = Metric2::why_not_spd(m.a(), m.b(), m.c());
      if (!why.empty()) throw InputError(e0_.where(), "spacings give a degenerate metric: " + why + at_point(uv));
      return m;
    }
    case Form::Tensor: {
      const double a = e0_(x, y), b = (*e1_)(x, y), c = (*e2_)(x, y);
      const std::string why = Metric2::why_not_spd(a, b, c);
      if (!why.empty()) {
        core::SourceRef where = e0_.where();
        const auto dot = where.key.rfind('.');
        if (dot != std::string::npos) where.key = where.key.substr(0, dot);
        throw InputError(where, why + at_point(uv));
      }
      return {a, b, c};
    }
  }
  return {};
}

std::unique_ptr<core::MetricField> read_background_csv(const std::string& path, const std::string& key) {
  if (path.size() > 5 && path.ends_with(".mesh")) {
    // A Medit mesh and, beside it, its .sol (the same name).
    core::MeditMesh mesh = core::read_medit_mesh(path, key);
    const std::string sol = path.substr(0, path.size() - 5) + ".sol";
    std::vector<Metric2> ms = core::read_medit_sol(sol, key, mesh.vertices.size());
    return std::make_unique<core::TriangleMetricField>(std::move(mesh.vertices), std::move(mesh.triangles), std::move(ms));
  }
  std::vector<core::Vec2> pts;
  std::vector<Metric2> ms;
  core::read_background_points(path, key, pts, ms);
  return std::make_unique<core::BackgroundMesh>(std::move(pts), std::move(ms));
}

std::unique_ptr<core::BackgroundMesh3> read_background3_csv(const std::string& path, const std::string& key) {
  std::vector<core::Vec3> pts;
  std::vector<core::Matrix3> ms;
  core::read_background3_points(path, key, pts, ms);
  return std::make_unique<core::BackgroundMesh3>(std::move(pts), std::move(ms));
}

std::unique_ptr<AnalyticMetricField3> AnalyticMetricField3::isotropic(Expression h) {
  std::vector<Expression> e;
  e.push_back(std::move(h));
  return std::unique_ptr<AnalyticMetricField3>(new AnalyticMetricField3(std::move(e)));
}

std::unique_ptr<AnalyticMetricField3> AnalyticMetricField3::tensor(std::vector<Expression> components) {
  MFP_CHECK(components.size() == 6, "a 3D tensor has six components");
  return std::unique_ptr<AnalyticMetricField3>(new AnalyticMetricField3(std::move(components)));
}

core::Matrix3 AnalyticMetricField3::at(const core::Vec3& x) const {
  auto where = [&] {
    std::ostringstream out;
    out.precision(10);
    out << " at (x, y, z) = (" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    return out.str();
  };
  if (e_.size() == 1) {
    const double h = e_[0](x.x(), x.y(), x.z());
    if (!(h > 0.0) || !std::isfinite(1.0 / (h * h))) {
      std::ostringstream msg;
      msg << "spacing \"" << e_[0].text() << "\" = " << h << " must be > 0" << where();
      throw InputError(e_[0].where(), msg.str());
    }
    return core::Matrix3::Identity() / (h * h);
  }
  double v[6];
  for (int k = 0; k < 6; ++k) v[k] = e_[k](x.x(), x.y(), x.z());
  core::Matrix3 m;
  m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  const std::string why = core::why_not_spd3(m);
  if (!why.empty()) {
    core::SourceRef at = e_[0].where();
    const auto dot = at.key.rfind('.');
    if (dot != std::string::npos) at.key = at.key.substr(0, dot);
    throw InputError(at, why + where());
  }
  return m;
}

}  // namespace mfp::io
