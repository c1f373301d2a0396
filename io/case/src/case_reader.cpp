// read_case(): the YAML case file, strictly: unknown keys, wrong types, missing keys and
// out-of-range values are InputErrors with file:line:column and the key.
#include "mfp/io/case.hpp"

#include "geometry_reader.hpp"
#include "mfp/io/expression.hpp"
#include "mfp/io/metric_spec.hpp"
#include "yaml_util.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace mfp::io {

using core::InputError;
using core::SourceRef;
using core::Vec2;
using detail::YamlReader;
using generator::Curve;
using generator::CurveUse;
using generator::NurbsCurve;

core::SourceRef Case::ref(const std::string& key) const {
  std::string k = key;
  while (!k.empty()) {
    const auto it = keys.find(k);
    if (it != keys.end()) {
      SourceRef r = it->second;
      r.key = key;
      return r;
    }
    const auto cut = k.find_last_of(".[");
    k = cut == std::string::npos ? std::string() : k.substr(0, cut);
  }
  const auto root = keys.find("");
  if (root != keys.end()) return {file, root->second.line, root->second.column, key};
  return {file, 0, 0, key};
}

const FlatGeometry& Case::flat() const {
  const FlatGeometry* f = std::get_if<FlatGeometry>(&geometry);
  MFP_CHECK(f != nullptr, "Case::flat() on a surface model");
  return *f;
}

double Case::size() const {
  if (const SurfaceGeometry* s = surface()) return generator::model_size(s->model);
  return flat().domain.size();
}

core::InputError Case::locate(const core::InputError& e) const {
  if (!e.where().file.empty()) return e;
  return InputError(ref(e.where().key), e.message());
}

namespace {

class CaseReader {
 public:
  CaseReader(const std::string& path, Case& c) : yaml_(path), case_(c) {}

  void read(const YAML::Node& root) {
    yaml_.expect_map(root, "", {"name", "geometry", "metric", "generator", "problem", "solver", "adapt", "output"});
    note(root, "");
    case_.name = root["name"] ? yaml_.string(root["name"], "name") : std::filesystem::path(case_.file).stem().string();
    read_geometry(yaml_.require(root, "", "geometry"));
    if (model_) read_metric3(yaml_.require(root, "", "metric"));
    else read_metric(yaml_.require(root, "", "metric"));
    if (root["generator"]) read_generator(root["generator"]);
    if (model_) {
      if (case_.generator.refinements > 1)
        yaml_.fail(root["generator"]["refinements"], "generator.refinements",
                   "refinements > 1 (the paper's background sequence) is for flat domains; a surface model is generated in one pass");
    }
    if (root["problem"]) read_problem(root["problem"]);
    if (root["solver"]) read_solver(root["solver"]);
    if (root["adapt"]) read_adapt(root["adapt"]);
    case_.output_dir = "out/" + case_.name;
    if (root["output"]) {
      const YAML::Node out = root["output"];
      yaml_.expect_map(out, "output", {"dir"});
      note(out, "output");
      if (out["dir"]) case_.output_dir = yaml_.string(out["dir"], "output.dir");
    }
    if (model_) {
      case_.geometry = SurfaceGeometry{std::move(*model_), metric_.form, metric_.where, std::move(metric3_)};
    } else {
      generator::Domain domain = generator::Domain::build(geometry_);
      case_.geometry = FlatGeometry{std::move(geometry_), std::move(domain), std::move(metric_)};
    }
  }

 private:
  void note(const YAML::Node& n, const std::string& key) { case_.keys[key] = yaml_.ref(n, key); }

  void read_geometry(const YAML::Node& g) {
    note(g, "geometry");
    geometry_.where = yaml_.ref(g, "geometry");
    if (g.IsMap() && (g["surfaces"] || g["patches"])) {
      yaml_.expect_map(g, "geometry", {"surfaces", "patches"});
      model_ = detail::read_model(yaml_, g);
      return;
    }
    yaml_.expect_map(g, "geometry", {"curves", "loops", "cracks"});
    detail::read_trim(yaml_, g, "geometry", geometry_, nullptr, false);
  }

  Expression expression(const YAML::Node& n, const std::string& key) {
    note(n, key);
    return Expression(yaml_.expression_text(n, key), {"x", "y"}, yaml_.ref(n, key));
  }

  // metric.background: the CSV named relative to the case file, read by `reader`; a file
  // error without a line is reported at the key.
  template <class Reader>
  auto read_background(const YAML::Node& n, Reader reader) {
    const std::string rel = yaml_.string(n, "metric.background");
    note(n, "metric.background");
    std::filesystem::path p(rel);
    if (p.is_relative()) p = std::filesystem::path(case_.file).parent_path() / p;
    try {
      return reader(p.string(), "metric.background");
    } catch (const InputError& e) {
      if (e.where().line == 0) throw InputError(yaml_.ref(n, "metric.background"), e.message() + " (" + p.string() + ")");
      throw;
    }
  }

  void read_metric(const YAML::Node& m) {
    yaml_.expect_map(m, "metric", {"h", "spacing", "tensor", "background"});
    note(m, "metric");
    if (m.size() != 1) yaml_.fail(m, "metric", "give exactly one of h, spacing, tensor, background (got " + std::to_string(m.size()) + ")");
    MetricSpec& spec = metric_;
    spec.where = yaml_.ref(m, "metric");
    if (m["h"]) {
      spec.form = MetricSpec::Form::Isotropic;
      Expression h = expression(m["h"], "metric.h");
      if (h.is_constant() && !(h(0, 0) > 0.0)) yaml_.fail(m["h"], "metric.h", "h must be > 0 (got " + h.text() + ")");
      spec.field = AnalyticMetricField::isotropic(std::move(h));
    } else if (m["spacing"]) {
      const YAML::Node s = m["spacing"];
      yaml_.expect_map(s, "metric.spacing", {"h1", "h2", "angle"});
      spec.form = MetricSpec::Form::Spacing;
      Expression h1 = expression(yaml_.require(s, "metric.spacing", "h1"), "metric.spacing.h1");
      Expression h2 = expression(yaml_.require(s, "metric.spacing", "h2"), "metric.spacing.h2");
      Expression angle =
          s["angle"] ? expression(s["angle"], "metric.spacing.angle") : Expression("0", {"x", "y"}, yaml_.ref(s, "metric.spacing.angle"));
      for (const Expression* e : {&h1, &h2})
        if (e->is_constant() && !((*e)(0, 0) > 0.0)) throw InputError(e->where(), "spacing must be > 0 (got " + e->text() + ")");
      spec.field = AnalyticMetricField::spacing(std::move(h1), std::move(h2), std::move(angle));
    } else if (m["tensor"]) {
      const YAML::Node t = m["tensor"];
      yaml_.expect_map(t, "metric.tensor", {"m11", "m12", "m22"});
      spec.form = MetricSpec::Form::Tensor;
      Expression a = expression(yaml_.require(t, "metric.tensor", "m11"), "metric.tensor.m11");
      Expression b = t["m12"] ? expression(t["m12"], "metric.tensor.m12") : Expression("0", {"x", "y"}, yaml_.ref(t, "metric.tensor.m12"));
      Expression c = expression(yaml_.require(t, "metric.tensor", "m22"), "metric.tensor.m22");
      if (a.is_constant() && b.is_constant() && c.is_constant()) {
        const std::string why = core::Metric2::why_not_spd(a(0, 0), b(0, 0), c(0, 0));
        if (!why.empty()) yaml_.fail(t, "metric.tensor", why);
      }
      spec.field = AnalyticMetricField::tensor(std::move(a), std::move(b), std::move(c));
    } else {
      spec.form = MetricSpec::Form::Background;
      spec.field = read_background(m["background"], read_background_csv);
    }
  }

  Expression expression3(const YAML::Node& n, const std::string& key) {
    note(n, key);
    return Expression(yaml_.expression_text(n, key), {"x", "y", "z"}, yaml_.ref(n, key));
  }

  // The metric of a surface model, in 3D: h(x, y, z), a tensor of six components, or a 3D
  // background point mesh.
  void read_metric3(const YAML::Node& m) {
    yaml_.expect_map(m, "metric", {"h", "spacing", "tensor", "background"});
    note(m, "metric");
    if (m.size() != 1) yaml_.fail(m, "metric", "give exactly one of h, tensor, background (got " + std::to_string(m.size()) + ")");
    metric_.where = yaml_.ref(m, "metric");
    if (m["spacing"])
      yaml_.fail(m["spacing"], "metric.spacing",
                 "spacing is for flat domains; on a surface model give h or a 3D tensor (m11 .. m33) of x, y, z");
    if (m["h"]) {
      metric_.form = MetricSpec::Form::Isotropic;
      Expression h = expression3(m["h"], "metric.h");
      if (h.is_constant() && !(h(0, 0, 0) > 0.0)) yaml_.fail(m["h"], "metric.h", "h must be > 0 (got " + h.text() + ")");
      metric3_ = AnalyticMetricField3::isotropic(std::move(h));
    } else if (m["tensor"]) {
      const YAML::Node t = m["tensor"];
      yaml_.expect_map(t, "metric.tensor", {"m11", "m12", "m13", "m22", "m23", "m33"});
      metric_.form = MetricSpec::Form::Tensor;
      std::vector<Expression> e;
      for (const char* k : {"m11", "m12", "m13", "m22", "m23", "m33"}) {
        const std::string key = std::string("metric.tensor.") + k;
        const bool diagonal = k[1] == k[2];
        if (t[k]) e.push_back(expression3(t[k], key));
        else if (diagonal) yaml_.require(t, "metric.tensor", k);
        else e.emplace_back("0", std::vector<std::string>{"x", "y", "z"}, yaml_.ref(t, key));
      }
      bool constant = true;
      for (const auto& x : e) constant = constant && x.is_constant();
      if (constant) {
        core::Matrix3 mm;
        mm << e[0](0, 0, 0), e[1](0, 0, 0), e[2](0, 0, 0), e[1](0, 0, 0), e[3](0, 0, 0), e[4](0, 0, 0), e[2](0, 0, 0), e[4](0, 0, 0),
            e[5](0, 0, 0);
        const std::string why = core::why_not_spd3(mm);
        if (!why.empty()) yaml_.fail(t, "metric.tensor", why);
      }
      metric3_ = AnalyticMetricField3::tensor(std::move(e));
    } else {
      metric_.form = MetricSpec::Form::Background;
      metric3_ = read_background(m["background"], read_background3_csv);
    }
  }

  void read_generator(const YAML::Node& g) {
    yaml_.expect_map(g, "generator",
                     {"refinements", "smoothing_sweeps", "max_points", "measure_r", "smoothing_r", "insertion_stop_fraction",
                      "max_insertion_passes", "offset_stop_after", "separation"});
    note(g, "generator");
    generator::GeneratorOptions& o = case_.generator;
    auto integer = [&](const char* k, long long lo, long long hi, auto& field) {
      if (!g[k]) return;
      const std::string key = std::string("generator.") + k;
      note(g[k], key);
      const long long v = yaml_.integer(g[k], key);
      if (v < lo || v > hi) {
        std::ostringstream msg;
        msg << k << " = " << v << " is out of range [" << lo << ", " << hi << "]";
        yaml_.fail(g[k], key, msg.str());
      }
      field = static_cast<std::remove_reference_t<decltype(field)>>(v);
    };
    auto real = [&](const char* k, double lo, double hi, bool open_lo, double& field) {
      if (!g[k]) return;
      const std::string key = std::string("generator.") + k;
      note(g[k], key);
      const double v = yaml_.number(g[k], key);
      if (v > hi || v < lo || (open_lo && v == lo)) {
        std::ostringstream msg;
        msg << k << " = " << v << " is out of range " << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
        yaml_.fail(g[k], key, msg.str());
      }
      field = v;
    };
    integer("refinements", 1, 20, o.refinements);
    integer("smoothing_sweeps", 0, 100, o.smoothing_sweeps);
    integer("max_points", 1, 2'000'000'000LL, o.max_points);
    integer("max_insertion_passes", 1, 10000, o.max_insertion_passes);
    integer("offset_stop_after", 0, 1000000, o.offset_stop_after);
    real("measure_r", 0.0, 10.0, true, o.measure_r);
    real("smoothing_r", 0.0, 10.0, true, o.smoothing_r);
    real("insertion_stop_fraction", 0.0, 0.5, false, o.insertion_stop_fraction);
    if (g["separation"]) {
      note(g["separation"], "generator.separation");
      const double v = yaml_.number(g["separation"], "generator.separation");
      if (!(v == 0.0 || (v >= o.insertion_distance && v < 1.0))) {
        std::ostringstream msg;
        msg << "separation = " << v << " must be 0 or in [" << o.insertion_distance << ", 1)";
        yaml_.fail(g["separation"], "generator.separation", msg.str());
      }
      o.separation = v;
    }
  }

  std::shared_ptr<Expression> shared_expression(const YAML::Node& n, const std::string& key) {
    // The problem's data on a surface model are functions of x, y, z.
    return std::make_shared<Expression>(model_ ? expression3(n, key) : expression(n, key));
  }

  // The curves that bound a surface model, by the names its boundary conditions use: a
  // model edge's name when the curve is one (used by one patch once: edges used twice are
  // inside the surface), else "patch.curve"; true for the boundary ones, false for the
  // edges inside.
  std::map<std::string, bool> surface_curves() const {
    std::map<std::string, int> uses;
    std::map<std::string, bool> out;
    for (const auto& patch : model_->patches) {
      std::vector<int> used;
      for (const auto& loop : patch.trim.loops)
        for (const auto& u : loop) used.push_back(u.curve);
      for (const auto& u : patch.trim.cracks) used.push_back(u.curve);
      for (int ci : used) {
        const std::string& edge = patch.curve_edge[static_cast<std::size_t>(ci)];
        if (!edge.empty()) ++uses[edge];
        else out[patch.id + "." + patch.trim.curves[static_cast<std::size_t>(ci)].id] = true;
      }
    }
    for (const auto& [edge, n] : uses) out[edge] = n < 2;
    return out;
  }

  // One entry of problem.boundary: its type, its curves (each given to `curve`, which checks
  // and records it), its value and, for Robin, alpha.
  template <class CurveReader>
  ProblemSpec::Boundary read_condition(const YAML::Node& e, const std::string& key, const ProblemSpec& spec, CurveReader curve) {
    yaml_.expect_map(e, key, {"curves", "type", "value", "alpha"});
    ProblemSpec::Boundary bc;
    bc.where = yaml_.ref(e, key);
    const std::string type = yaml_.string(yaml_.require(e, key, "type"), key + ".type");
    if (type == "dirichlet") bc.type = solver::BcType::Dirichlet;
    else if (type == "neumann") bc.type = solver::BcType::Neumann;
    else if (type == "robin") bc.type = solver::BcType::Robin;
    else yaml_.fail(e["type"], key + ".type", "unknown condition '" + type + "'; one of dirichlet, neumann, robin");
    const YAML::Node curves = yaml_.require(e, key, "curves");
    yaml_.expect_sequence(curves, key + ".curves");
    for (std::size_t j = 0; j < curves.size(); ++j) curve(curves[j], YamlReader::index(key + ".curves", j), bc);
    const YAML::Node value = yaml_.require(e, key, "value");
    if (value.IsScalar() && value.Scalar() == "exact") {
      if (!spec.exact) yaml_.fail(value, key + ".value", "value: exact needs problem.exact");
    } else {
      bc.value = shared_expression(value, key + ".value");
    }
    if (bc.type == solver::BcType::Robin) bc.alpha = shared_expression(yaml_.require(e, key, "alpha"), key + ".alpha");
    else if (e["alpha"]) yaml_.fail(e["alpha"], key + ".alpha", "alpha is for robin conditions only");
    return bc;
  }

  // problem.boundary on a surface model: conditions on the curves that bound the surface, by
  // name (surface_curves); a closed surface needs none.
  void read_surface_boundary(const YAML::Node& p, ProblemSpec& spec) {
    const std::map<std::string, bool> curves = surface_curves();
    std::string names;
    for (const auto& [name, bounding] : curves)
      if (bounding) names += (names.empty() ? "" : ", ") + name;
    std::map<std::string, std::string> given;
    const YAML::Node b = p["boundary"];
    if (b) {
      yaml_.expect_sequence(b, "problem.boundary");
      for (std::size_t i = 0; i < b.size(); ++i) {
        const std::string key = YamlReader::index("problem.boundary", i);
        spec.boundary.push_back(
            read_condition(b[i], key, spec, [&](const YAML::Node& n, const std::string& ckey, ProblemSpec::Boundary& bc) {
              const std::string id = yaml_.string(n, ckey);
              const auto it = curves.find(id);
              if (it == curves.end())
                yaml_.fail(n, ckey,
                           "no curve of the surface is named '" + id + "' (its boundary curves: " + (names.empty() ? "none" : names) + ")");
              if (!it->second) yaml_.fail(n, ckey, "'" + id + "' is a model edge inside the surface (used twice), not a boundary");
              if (given.count(id)) yaml_.fail(n, ckey, "curve '" + id + "' already has a condition (" + given[id] + ")");
              given[id] = key;
              bc.curve_names.push_back(id);
            }));
      }
    }
    for (const auto& [name, bounding] : curves)
      if (bounding && !given.count(name))
        yaml_.fail(b ? b : p, "problem.boundary", "boundary curve '" + name + "' of the surface has no condition");
  }

  void read_problem(const YAML::Node& p) {
    yaml_.expect_map(p, "problem", {"pde", "diffusion", "velocity", "reaction", "source", "exact", "boundary"});
    note(p, "problem");
    ProblemSpec spec;
    spec.where = yaml_.ref(p, "problem");
    spec.diffusion_where = p["diffusion"] ? yaml_.ref(p["diffusion"], "problem.diffusion") : spec.where.child("diffusion");
    if (p["pde"]) {
      const std::string pde = yaml_.string(p["pde"], "problem.pde");
      if (pde == "poisson") spec.pde = ProblemSpec::Pde::Poisson;
      else if (pde == "convection_diffusion") spec.pde = ProblemSpec::Pde::ConvectionDiffusion;
      else yaml_.fail(p["pde"], "problem.pde", "unknown pde '" + pde + "'; one of poisson, convection_diffusion");
    }
    if (p["diffusion"]) {
      spec.diffusion = shared_expression(p["diffusion"], "problem.diffusion");
      if (spec.diffusion->is_constant() && !((*spec.diffusion)(0, 0) > 0.0))
        yaml_.fail(p["diffusion"], "problem.diffusion", "diffusion k must be > 0");
    }
    if (p["velocity"]) {
      if (spec.pde != ProblemSpec::Pde::ConvectionDiffusion)
        yaml_.fail(p["velocity"], "problem.velocity", "a velocity needs pde: convection_diffusion");
      const YAML::Node v = p["velocity"];
      const std::size_t dims = model_ ? 3 : 2;
      if (!v.IsSequence() || v.size() != dims)
        yaml_.fail(v, "problem.velocity", model_ ? "expected [a_x, a_y, a_z] on a surface model" : "expected [a_x, a_y]");
      spec.velocity_x = shared_expression(v[0], "problem.velocity[0]");
      spec.velocity_y = shared_expression(v[1], "problem.velocity[1]");
      if (model_) spec.velocity_z = shared_expression(v[2], "problem.velocity[2]");
    } else if (spec.pde == ProblemSpec::Pde::ConvectionDiffusion) {
      yaml_.fail(p, "problem.velocity", "pde: convection_diffusion needs a velocity [a_x, a_y]");
    }
    if (p["reaction"]) spec.reaction = shared_expression(p["reaction"], "problem.reaction");
    if (p["source"]) spec.source = shared_expression(p["source"], "problem.source");
    if (p["exact"]) spec.exact = shared_expression(p["exact"], "problem.exact");

    if (model_) {
      read_surface_boundary(p, spec);
      case_.problem = std::move(spec);
      return;
    }
    const YAML::Node b = yaml_.require(p, "problem", "boundary");
    yaml_.expect_sequence(b, "problem.boundary");
    std::map<int, std::string> given;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const std::string key = YamlReader::index("problem.boundary", i);
      spec.boundary.push_back(read_condition(b[i], key, spec, [&](const YAML::Node& n, const std::string& ckey, ProblemSpec::Boundary& bc) {
        const std::string id = yaml_.string(n, ckey);
        const int ci = geometry_.find_curve(id);
        if (ci < 0) yaml_.fail(n, ckey, "no curve has the id '" + id + "'");
        if (given.count(ci)) yaml_.fail(n, ckey, "curve '" + id + "' already has a condition (" + given[ci] + ")");
        given[ci] = key;
        bc.curves.push_back(ci);
      }));
    }
    // Every curve of the boundary needs a condition.
    std::vector<int> used;
    for (const auto& loop : geometry_.loops)
      for (const auto& u : loop) used.push_back(u.curve);
    for (const auto& u : geometry_.cracks) used.push_back(u.curve);
    for (int ci : used)
      if (!given.count(ci)) yaml_.fail(b, "problem.boundary", "boundary curve '" + geometry_.curves[ci].id + "' has no condition");
    case_.problem = std::move(spec);
  }

  void read_solver(const YAML::Node& g) {
    yaml_.expect_map(
        g, "solver",
        {"stencil_size", "basis", "linear_solver", "stabilization", "max_condition", "tolerance", "max_iterations", "direct_limit",
         "crosswind", "ilut_drop", "ilut_fill", "weight_width", "petsc_options", "source", "collocation", "corner_singularities"});
    note(g, "solver");
    solver::SolverOptions& o = case_.solver;
    auto choice = [&](const char* k, const std::vector<std::string>& names) {
      return yaml_.choice(g[k], std::string("solver.") + k, names);
    };
    if (g["basis"]) o.basis = static_cast<solver::Basis>(choice("basis", solver::basis_names()));
    if (g["linear_solver"])
      o.linear_solver = static_cast<solver::LinearSolverKind>(choice("linear_solver", {"auto", "direct", "iterative", "petsc"}));
    if (g["petsc_options"]) o.petsc_options = yaml_.string(g["petsc_options"], "solver.petsc_options");
    o.petsc_options_where = yaml_.ref(g["petsc_options"] ? g["petsc_options"] : g, "solver.petsc_options");
    if (g["stabilization"])
      o.stabilization = choice("stabilization", {"fic", "none"}) == 0 ? solver::Stabilization::Fic : solver::Stabilization::None;
    if (g["source"]) o.source = choice("source", {"mean", "point"}) == 0 ? solver::SourceRule::Mean : solver::SourceRule::Point;
    if (g["collocation"]) o.collocation = static_cast<solver::Collocation>(choice("collocation", {"auto", "square", "least_squares"}));
    if (g["corner_singularities"]) o.corner_singularities = choice("corner_singularities", {"enrich", "none"}) == 0;
    if (model_ && g["source"] && o.source == solver::SourceRule::Mean)
      yaml_.fail(g["source"], "solver.source", "source: mean is for flat domains; a surface model's rows take the point values");
    if (g["stencil_size"]) o.stencil_size = yaml_.small_integer(g["stencil_size"], "solver.stencil_size");
    if (g["max_iterations"]) o.max_iterations = yaml_.small_integer(g["max_iterations"], "solver.max_iterations");
    if (g["direct_limit"])
      o.direct_limit = static_cast<std::size_t>(std::max(0LL, yaml_.integer(g["direct_limit"], "solver.direct_limit")));
    if (g["max_condition"]) o.max_condition = yaml_.number(g["max_condition"], "solver.max_condition");
    if (g["tolerance"]) o.tolerance = yaml_.number(g["tolerance"], "solver.tolerance");
    if (g["crosswind"]) o.crosswind = yaml_.number(g["crosswind"], "solver.crosswind");
    if (g["weight_width"]) o.weight_width = yaml_.number(g["weight_width"], "solver.weight_width");
    if (g["ilut_drop"]) o.ilut_drop = yaml_.number(g["ilut_drop"], "solver.ilut_drop");
    if (g["ilut_fill"]) o.ilut_fill = yaml_.small_integer(g["ilut_fill"], "solver.ilut_fill");
    const std::string why = o.validate();
    if (!why.empty()) {
      const std::string field = why.substr(0, why.find(' '));
      const YAML::Node at = g[field] ? g[field] : g;
      yaml_.fail(at, "solver." + field, why);
    }
  }

  void read_adapt(const YAML::Node& g) {
    yaml_.expect_map(g, "adapt", {"levels",      "target_error", "max_points",     "estimator",        "norm",
                                  "lp",          "metric_order", "estimate_basis", "estimate_stencil", "estimate_weights",
                                  "h_min",       "h_max",        "max_anisotropy", "gradation",        "mode",
                                  "anisotropic", "size",         "max_refinement", "growth",           "coupling",
                                  "time_limit",  "baseline"});
    note(g, "adapt");
    case_.has_adapt = true;
    adapt::AdaptOptions& o = case_.adapt;
    auto pick = [&](const char* k, const std::vector<std::string>& names) { return yaml_.choice(g[k], std::string("adapt.") + k, names); };
    auto num = [&](const char* k, double& field) {
      if (g[k]) {
        note(g[k], std::string("adapt.") + k);
        field = yaml_.number(g[k], std::string("adapt.") + k);
      }
    };
    if (g["levels"]) o.levels = yaml_.small_integer(g["levels"], "adapt.levels");
    if (g["metric_order"]) {
      o.metric_order = yaml_.small_integer(g["metric_order"], "adapt.metric_order");
      if (o.metric_order == 0) yaml_.fail(g["metric_order"], "adapt.metric_order", "metric_order = 0 must be 2 or 3");
    }
    if (g["estimate_basis"])
      o.estimate_basis = static_cast<solver::Basis>(pick("estimate_basis", solver::basis_names(solver::Basis::Cubic)) +
                                                    static_cast<int>(solver::Basis::Cubic));
    if (g["estimate_stencil"]) o.estimate_stencil = yaml_.small_integer(g["estimate_stencil"], "adapt.estimate_stencil");
    if (g["estimate_weights"]) o.estimate_area_weights = pick("estimate_weights", {"area", "plain"}) == 0;
    if (g["max_points"]) {
      const long long v = yaml_.integer(g["max_points"], "adapt.max_points");
      if (v < 1) yaml_.fail(g["max_points"], "adapt.max_points", "max_points must be >= 1");
      o.max_points = static_cast<std::size_t>(v);
    }
    if (g["estimator"]) o.estimator = pick("estimator", {"recovery", "exact"}) == 0 ? adapt::Estimator::Recovery : adapt::Estimator::Exact;
    if (g["norm"]) o.norm = pick("norm", {"max", "rms"}) == 0 ? adapt::Norm::Max : adapt::Norm::Rms;
    if (g["mode"]) o.mode = pick("mode", {"adaptive", "uniform"}) == 0 ? adapt::Mode::Adaptive : adapt::Mode::Uniform;
    if (g["anisotropic"]) o.anisotropic = yaml_.boolean(g["anisotropic"], "adapt.anisotropic");
    if (g["size"]) o.size = pick("size", {"defect", "model"}) == 0 ? adapt::Size::Defect : adapt::Size::Model;
    if (g["baseline"]) case_.adapt_baseline = yaml_.boolean(g["baseline"], "adapt.baseline");
    if (case_.adapt_baseline && o.mode == adapt::Mode::Uniform)
      yaml_.fail(g["baseline"], "adapt.baseline",
                 "baseline: true runs the uniform baseline next to an adaptive run; mode is uniform already");
    num("target_error", o.target_error);
    if (g["lp"]) {
      // lp: inf is the L-infinity limit of the normalisation (docs/adapt.md, "Choosing lp").
      note(g["lp"], "adapt.lp");
      const YAML::Node n = g["lp"];
      if (n.IsScalar() && (n.Scalar() == "inf" || n.Scalar() == ".inf" || n.Scalar() == "infinity"))
        o.lp = std::numeric_limits<double>::infinity();
      else o.lp = yaml_.number(n, "adapt.lp");
    }
    num("h_min", o.h_min);
    num("h_max", o.h_max);
    num("max_anisotropy", o.max_anisotropy);
    num("gradation", o.gradation);
    num("max_refinement", o.max_refinement);
    num("growth", o.growth);
    num("coupling", o.fit.coupling);
    num("time_limit", o.time_limit);
    if (o.estimator == adapt::Estimator::Exact && !(case_.problem && case_.problem->exact))
      yaml_.fail(g["estimator"], "adapt.estimator", "estimator: exact needs problem.exact");
    const std::string why = o.validate(case_.solver.basis);
    if (!why.empty()) {
      std::string field = why.substr(0, why.find(' '));
      if (why.rfind("h_min", 0) == 0 && why.find("exceed") != std::string::npos) field = "h_min";
      const YAML::Node at = g[field] ? g[field] : g;
      yaml_.fail(at, "adapt." + field, why);
    }
    if (!(o.fit.coupling >= 0.0)) yaml_.fail(g["coupling"], "adapt.coupling", "coupling must be >= 0");
  }

  YamlReader yaml_;
  Case& case_;
  // The geometry and metric as read; read() ends by making them the case's FlatGeometry
  // (with its domain built and checked) or SurfaceGeometry.
  generator::Geometry geometry_;
  std::optional<generator::SurfaceModel> model_;
  MetricSpec metric_;
  std::shared_ptr<const core::MetricField3> metric3_;
};

}  // namespace

namespace {
// The YAML parser quotes the offending bytes; keep the one-line message printable.
std::string printable(const std::string& s) {
  std::string out;
  for (const unsigned char ch : s) {
    if (ch >= 0x20 && ch < 0x7f) {
      out += static_cast<char>(ch);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", ch);
      out += hex;
    }
  }
  return out;
}
}  // namespace

Case parse_case(const std::string& text, const std::string& path) {
  Case c;
  c.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line + 1, e.mark.column + 1, ""}, "YAML syntax error: " + printable(e.msg));
  }
  if (!root.IsMap()) throw InputError({path, 1, 1, ""}, "a case file is a map of sections (geometry, metric, ...)");
  CaseReader(path, c).read(root);
  return c;
}

Case read_case(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec)) throw InputError({path, 0, 0, ""}, "cannot open the case file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_case(text, path);
}

}  // namespace mfp::io
