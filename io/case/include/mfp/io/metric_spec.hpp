// Metric fields given by expressions of x and y (the case file's `metric:` forms h,
// spacing and tensor), and the background-mesh CSV reader (`metric: {background: file}`).
#pragma once

#include "mfp/core/metric_field.hpp"
#include "mfp/io/expression.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mfp::io {

// Every evaluation checks the result: h > 0, finite, symmetric positive definite; a failure
// is an InputError naming the key and the point.
class AnalyticMetricField final : public core::MetricField {
 public:
  static std::unique_ptr<AnalyticMetricField> isotropic(Expression h);
  static std::unique_ptr<AnalyticMetricField> spacing(Expression h1, Expression h2, Expression angle);
  static std::unique_ptr<AnalyticMetricField> tensor(Expression m11, Expression m12, Expression m22);
  core::Metric2 at(const core::Vec2& uv) const override;
  bool thread_safe() const override { return true; }  // Expressions are

 private:
  enum class Form { Isotropic, Spacing, Tensor };
  AnalyticMetricField(Form form, Expression e0, std::optional<Expression> e1, std::optional<Expression> e2);
  Form form_;
  Expression e0_;
  std::optional<Expression> e1_, e2_;
};

// A 3D metric of x, y, z for surface models: h (isotropic, M = I / h^2) or the six
// components m11, m12, m13, m22, m23, m33; every evaluation is checked (finite, SPD).
class AnalyticMetricField3 final : public core::MetricField3 {
 public:
  static std::unique_ptr<AnalyticMetricField3> isotropic(Expression h);
  static std::unique_ptr<AnalyticMetricField3> tensor(std::vector<Expression> components);
  core::Matrix3 at(const core::Vec3& x) const override;
  bool thread_safe() const override { return true; }

 private:
  explicit AnalyticMetricField3(std::vector<Expression> e) : e_(std::move(e)) {}
  std::vector<Expression> e_;
};

// Reads a CSV with the header x,y,z,m11,m12,m13,m22,m23,m33 (a 3D background mesh).
std::unique_ptr<core::BackgroundMesh3> read_background3_csv(const std::string& path, const std::string& key);

// A 2D background: a CSV (x,y,m11,m12,m22; core::read_background_points) as a nearest-node
// background mesh, or a Medit .mesh with its .sol beside it (core/medit.hpp) as a metric
// interpolated on the triangles (core::TriangleMetricField).
std::unique_ptr<core::MetricField> read_background_csv(const std::string& path, const std::string& key);

}  // namespace mfp::io
