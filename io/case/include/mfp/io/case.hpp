// Case files (YAML): read_case() turns a file into a validated Case, or throws a
// core::InputError naming file:line:column and the key. The format is documented in
// docs/case-files.md.
#pragma once

#include "mfp/adapt/options.hpp"
#include "mfp/core/error.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/generator/geometry/geometry.hpp"
#include "mfp/generator/surface_model.hpp"
#include "mfp/io/expression.hpp"
#include "mfp/solver/problem.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mfp::io {

struct MetricSpec {
  enum class Form { Isotropic, Spacing, Tensor, Background };
  Form form = Form::Isotropic;
  std::shared_ptr<const core::MetricField> field;
  core::SourceRef where;
};

// The case file's `problem:` section.
struct ProblemSpec {
  enum class Pde { Poisson, ConvectionDiffusion };
  Pde pde = Pde::Poisson;
  std::shared_ptr<Expression> diffusion, velocity_x, velocity_y, velocity_z, reaction, source, exact;
  struct Boundary {
    std::vector<int> curves;               // flat domains: curve indices
    std::vector<std::string> curve_names;  // surface models: the bounding curves' names
    solver::BcType type = solver::BcType::Dirichlet;
    std::shared_ptr<Expression> value;  // empty when the value is `exact`
    std::shared_ptr<Expression> alpha;  // Robin
    core::SourceRef where;
  };
  std::vector<Boundary> boundary;
  core::SourceRef where;
  core::SourceRef diffusion_where;
};

// A flat domain: its curves as read, the domain built from them (checked and oriented),
// and its metric.
struct FlatGeometry {
  generator::Geometry geometry;
  generator::Domain domain;
  MetricSpec metric;
};

// A surface model (geometry: {surfaces:, patches:}) and its metric in 3D.
struct SurfaceGeometry {
  generator::SurfaceModel model;
  MetricSpec::Form form = MetricSpec::Form::Isotropic;
  core::SourceRef where;
  std::shared_ptr<const core::MetricField3> metric;
};

struct Case {
  std::string file;  // as given on the command line
  std::string name;
  std::variant<FlatGeometry, SurfaceGeometry> geometry;
  generator::GeneratorOptions generator;
  std::optional<ProblemSpec> problem;
  solver::SolverOptions solver;
  adapt::AdaptOptions adapt;
  bool adapt_baseline = false;  // adapt.baseline: also run the uniform baseline (into DIR/uniform)
  bool has_adapt = false;
  std::string output_dir;
  // Where each key that was read stands in the file.
  std::map<std::string, core::SourceRef> keys;

  // The flat domain (a broken invariant on a surface model: test surface() first) and
  // the surface model (nullptr for a flat domain).
  const FlatGeometry& flat() const;
  const SurfaceGeometry* surface() const { return std::get_if<SurfaceGeometry>(&geometry); }
  // The model's size: the domain's, or the surface model's.
  double size() const;

  // The location of a key (or of its nearest given parent, or the file itself).
  core::SourceRef ref(const std::string& key) const;
  // An InputError without a file (raised by a library module) gets this case's location.
  core::InputError locate(const core::InputError& e) const;
};

Case read_case(const std::string& path);
// The same from the file's text; `path` names it in errors and anchors relative file names.
Case parse_case(const std::string& text, const std::string& path);

// The solver's Problem for this case (requires `problem:`). Boundary values `exact` become
// u (Dirichlet), k du/dn (Neumann) and k du/dn + alpha u (Robin) of the exact solution, with
// du/dn by fourth-order central differences of the expression (step 1e-3 x the case size).
// On a surface model the data are functions of (x, y, z) (Problem::surface) and the
// conditions are given by curve name (Problem::condition_names).
solver::Problem make_problem(const Case& c);
// The exact solution at every node of the cloud (requires problem.exact).
std::vector<double> exact_at(const Case& c, const core::PointCloud& cloud);

}  // namespace mfp::io
