// The Python module `mfp` (docs/python.md): read a case, generate its cloud, solve its
// problem, run its adaptive loop; clouds and solutions as numpy arrays; a metric may be a
// Python callable. Bad input raises mfp.InputError with mfp's one-line message.
#include "mfp/core/error.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/io/case.hpp"
#include "mfp/io/generate.hpp"
#include "mfp/solver/solver.hpp"
#include "mfp/version.hpp"

#include "../app/adapt_run.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;

namespace mfp::python {

namespace {

using Array = py::array_t<double>;

// A metric given as a Python callable f(x, y): a spacing h (isotropic), or the components
// (m11, m12, m22). The generator asks for it on the calling thread, holding the GIL.
class CallableMetric final : public core::MetricField {
 public:
  explicit CallableMetric(py::function f) : f_(std::move(f)) {}
  core::Metric2 at(const core::Vec2& p) const override {
    py::object v;
    try {
      v = f_(p.x(), p.y());
    } catch (py::error_already_set& e) {
      throw core::InputError({"<python>", 0, 0, "metric"}, std::string("the metric function raised ") + e.what());
    }
    if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) {
      const double h = v.cast<double>();
      if (!(h > 0.0) || !std::isfinite(h))
        throw core::InputError({"<python>", 0, 0, "metric"}, "the metric function gave h = " + std::to_string(h) + " at (" +
                                                                 std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                                                                 "); h must be > 0 and finite");
      return core::Metric2::isotropic(h);
    }
    const auto m = v.cast<std::vector<double>>();
    if (m.size() != 3) throw core::InputError({"<python>", 0, 0, "metric"}, "the metric function must return h or (m11, m12, m22)");
    const core::Metric2 out(m[0], m[1], m[2]);
    if (!(m[0] > 0.0 && m[0] * m[2] - m[1] * m[1] > 0.0) || !std::isfinite(m[0] + m[1] + m[2]))
      throw core::InputError({"<python>", 0, 0, "metric"}, "the metric function's tensor is not symmetric positive definite at (" +
                                                               std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    return out;
  }

 private:
  py::function f_;
};

// The case with its metric replaced by `metric` (a callable), when one is given.
io::Case with_metric(const io::Case& c, const py::object& metric) {
  if (metric.is_none()) return c;
  if (c.surface()) throw core::InputError(c.ref("metric"), "a Python metric function works on flat domains (x, y) only");
  io::Case out = c;
  std::get<io::FlatGeometry>(out.geometry).metric.field = std::make_shared<CallableMetric>(metric.cast<py::function>());
  return out;
}

Array column(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A generated cloud: numpy arrays of its nodes.
struct Cloud {
  Array points, metric, alpha, normal;
  py::array_t<std::int8_t> kind;
  py::array_t<int> nc, curve;
  std::vector<std::string> curve_names;
  std::string summary;
  std::size_t size = 0;
};

Cloud make_cloud(const io::GeneratedCase& g) {
  const core::PointCloud& c = g.result.cloud;
  const py::ssize_t n = static_cast<py::ssize_t>(c.size());
  Cloud out;
  out.size = c.size();
  const py::ssize_t dim = g.surface ? 3 : 2;
  out.points = Array({n, dim});
  out.metric = Array({n, py::ssize_t{3}});
  out.normal = Array({n, py::ssize_t{2}});
  out.kind = py::array_t<std::int8_t>(n);
  out.nc = py::array_t<int>(n);
  out.curve = py::array_t<int>(n);
  auto p = out.points.mutable_unchecked<2>();
  auto m = out.metric.mutable_unchecked<2>();
  auto nr = out.normal.mutable_unchecked<2>();
  auto k = out.kind.mutable_unchecked<1>();
  auto nc = out.nc.mutable_unchecked<1>();
  auto cv = out.curve.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (g.surface)
      for (int d = 0; d < 3; ++d) p(i, d) = c.xyz[u][d];
    else
      for (int d = 0; d < 2; ++d) p(i, d) = c.uv[u][d];
    m(i, 0) = c.metric[u].a();
    m(i, 1) = c.metric[u].b();
    m(i, 2) = c.metric[u].c();
    nr(i, 0) = c.normal[u].x();
    nr(i, 1) = c.normal[u].y();
    k(i) = static_cast<std::int8_t>(c.kind[u]);
    nc(i) = g.result.quality.nc[u];
    cv(i) = c.curve[u];
  }
  out.alpha = column(g.result.quality.alpha);
  out.curve_names = c.curve_names;
  out.summary = g.result.summary.brief_report();
  return out;
}

struct Solution {
  Cloud cloud;
  Array uh;
  py::object uexact = py::none(), err = py::none();
  py::dict errors;  // max_abs, rms_abs, max_rel, rms_rel (empty without an exact solution)
  std::string summary;
  std::string linear_solver;
  int iterations = 0;
  double residual = 0.0;
};

io::GeneratedCase generate_case(const io::Case& c) {
  return io::located(c, [&] { return io::generate(c); });
}

Solution solve_case(const io::Case& given, const py::object& metric) {
  const io::Case c = with_metric(given, metric);
  if (!c.problem) throw core::InputError(c.ref("problem"), "solve needs a problem section (see docs/case-files.md)");
  if (c.surface()) throw core::InputError(c.ref("problem"), "problems are solved on flat domains");
  return io::located(c, [&] {
    const io::GeneratedCase g = io::generate(c);
    const solver::Solution s = solver::solve(g.result.cloud, io::make_problem(c), c.solver);
    if (!s.summary.converged) throw std::runtime_error("the solve failed: " + s.summary.message);
    Solution out;
    out.cloud = make_cloud(g);
    out.uh = column(s.u);
    out.summary = s.summary.brief_report();
    out.linear_solver = s.summary.linear_solver;
    out.iterations = s.summary.iterations;
    out.residual = s.summary.residual;
    if (c.problem->exact) {
      const std::vector<double> exact = io::exact_at(c, g.result.cloud);
      std::vector<double> err(exact.size());
      for (std::size_t i = 0; i < exact.size(); ++i) err[i] = s.u[i] - exact[i];
      out.uexact = column(exact);
      out.err = column(err);
      const solver::ErrorNorms e = solver::error_norms(s.u, exact);
      out.errors["max_abs"] = e.max_abs;
      out.errors["rms_abs"] = e.rms_abs;
      out.errors["max_rel"] = e.max_rel;
      out.errors["rms_rel"] = e.rms_rel;
    }
    return out;
  });
}

// The convergence table of an adaptive run into out_dir (the files of mfp adapt), one dict
// per level with convergence.csv's columns.
py::list adapt_case(const io::Case& given, const std::string& out_dir, bool resume, const py::object& metric) {
  const io::Case c = with_metric(given, metric);
  if (c.surface()) throw core::InputError(c.ref("adapt"), "adapt works on flat domains");
  if (!c.problem) throw core::InputError(c.ref("problem"), "adapt needs a problem section (see docs/case-files.md)");
  app::AdaptFlags flags;
  flags.resume = resume;
  flags.progress = false;
  const app::RunOutcome run = io::located(
      c, [&] { return app::adapt_run(c, io::make_problem(c), c.adapt, out_dir.empty() ? c.output_dir : out_dir, flags, c.name, false); });
  py::list table;
  for (const io::LevelRecord& r : run.levels) {
    py::dict row;
    row["level"] = r.level;
    row["points"] = r.points;
    row["err_max"] = r.exact ? py::cast(r.err_max) : py::none();
    row["err_rms"] = r.exact ? py::cast(r.err_rms) : py::none();
    row["est_max"] = r.est_max;
    row["est_rms"] = r.est_rms;
    row["effectivity"] = r.exact ? py::cast(r.effectivity) : py::none();
    row["alpha_1.1"] = r.alpha;
    row["nc_mean"] = r.nc_mean;
    row["t_total"] = r.t_total;
    table.append(row);
  }
  if (run.failed) throw std::runtime_error(c.name + ": " + run.stop_reason);
  return table;
}

}  // namespace

}  // namespace mfp::python

PYBIND11_MODULE(_mfp, m) {
  using namespace mfp;
  using namespace mfp::python;
  m.doc() = "mfp: metric finite points (anisotropic point clouds, the finite point method, adaptive refinement)";
  m.attr("__version__") = mfp::version();
  m.attr("KINDS") = py::make_tuple("control", "boundary", "interior");
  static py::exception<core::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  py::class_<io::Case>(m, "Case", "a case file read and checked (mfp.read_case)")
      .def_readonly("name", &io::Case::name)
      .def_readonly("file", &io::Case::file)
      .def_readonly("output_dir", &io::Case::output_dir)
      .def_property_readonly("has_problem", [](const io::Case& c) { return c.problem.has_value(); })
      .def_property_readonly("is_surface", [](const io::Case& c) { return c.surface() != nullptr; })
      .def("__repr__", [](const io::Case& c) { return "<mfp.Case '" + c.name + "' from " + c.file + ">"; });

  py::class_<Cloud>(m, "Cloud", "a generated point cloud; every per-node field is a numpy array")
      .def_readonly("points", &Cloud::points, "(N, 2) positions, (N, 3) on a surface model")
      .def_readonly("kind", &Cloud::kind, "node kinds: 0 control, 1 boundary, 2 interior (mfp.KINDS)")
      .def_readonly("metric", &Cloud::metric, "(N, 3): m11, m12, m22 of the metric at each node")
      .def_readonly("normal", &Cloud::normal, "(N, 2) outward normals of boundary nodes (0 inside)")
      .def_readonly("alpha", &Cloud::alpha, "alpha(1.1) at each node")
      .def_readonly("nc", &Cloud::nc, "NC(1.1) at each node")
      .def_readonly("curve", &Cloud::curve, "boundary curve index (into curve_names), -1 inside")
      .def_readonly("curve_names", &Cloud::curve_names)
      .def_readonly("summary", &Cloud::summary, "the generator's one-line report")
      .def("__len__", [](const Cloud& c) { return c.size; });

  py::class_<Solution>(m, "Solution", "a solved problem on its cloud")
      .def_readonly("cloud", &Solution::cloud)
      .def_readonly("uh", &Solution::uh, "the solution at every node")
      .def_readonly("uexact", &Solution::uexact, "the exact solution at every node (None when the case gives none)")
      .def_readonly("err", &Solution::err, "uh - uexact (None without an exact solution)")
      .def_readonly("errors", &Solution::errors, "max_abs, rms_abs, max_rel, rms_rel (empty without an exact solution)")
      .def_readonly("summary", &Solution::summary, "the solver's one-line report")
      .def_readonly("linear_solver", &Solution::linear_solver)
      .def_readonly("iterations", &Solution::iterations)
      .def_readonly("residual", &Solution::residual);

  m.def(
      "read_case", [](const std::string& path) { return io::read_case(path); }, py::arg("path"),
      "Reads and checks a case file; bad input raises mfp.InputError.");
  m.def("parse_case", &io::parse_case, py::arg("text"), py::arg("path") = "<string>", "A case from YAML text.");
  m.def(
      "generate", [](const io::Case& c, const py::object& metric) { return make_cloud(generate_case(with_metric(c, metric))); },
      py::arg("case"), py::arg("metric") = py::none(),
      "The case's point cloud. metric: a callable f(x, y) giving h or (m11, m12, m22), instead of the case's metric.");
  m.def("solve", &solve_case, py::arg("case"), py::arg("metric") = py::none(), "Generates the case's cloud and solves its problem.");
  m.def("adapt", &adapt_case, py::arg("case"), py::arg("out_dir") = "", py::arg("resume") = false, py::arg("metric") = py::none(),
        "Runs the case's adaptive loop into out_dir (the files of mfp adapt); returns the convergence table, one dict per level.");
}
