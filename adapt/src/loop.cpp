#include "mfp/adapt/loop.hpp"

#include "mfp/adapt/next_metrics.hpp"
#include "mfp/core/error.hpp"
#include "mfp/core/parallel.hpp"
#include "mfp/core/timer.hpp"
#include "mfp/solver/processes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mfp::adapt {

namespace {

class ScaledField final : public core::MetricField {
 public:
  ScaledField(std::shared_ptr<const core::MetricField> base, double s) : base_(std::move(base)), s_(s) {}
  core::Metric2 at(const core::Vec2& p) const override { return base_->at(p).scaled(s_); }
  bool thread_safe() const override { return base_->thread_safe(); }

 private:
  std::shared_ptr<const core::MetricField> base_;
  double s_;
};

class ScaledField3 final : public core::MetricField3 {
 public:
  ScaledField3(std::shared_ptr<const core::MetricField3> base, double s) : base_(std::move(base)), s_(s) {}
  core::Matrix3 at(const core::Vec3& x) const override { return s_ * base_->at(x); }
  bool thread_safe() const override { return base_->thread_safe(); }

 private:
  std::shared_ptr<const core::MetricField3> base_;
  double s_;
};

}  // namespace

std::string AdaptResult::brief_report() const {
  return std::to_string(levels) + (levels == 1 ? " level" : " levels") + (failed ? "; FAILED: " : "; stopped: ") + stop_reason;
}

double headline_error(const AdaptOptions& o, bool exact_known, double err_max, double err_rms, double est_max, double est_rms) {
  if (o.estimator == Estimator::Exact && exact_known) return o.norm == Norm::Max ? err_max : err_rms;
  return o.norm == Norm::Max ? est_max : est_rms;
}

std::string stop_after(const AdaptOptions& o, int level, std::size_t points, double headline) {
  if (o.target_error > 0.0 && headline <= o.target_error) return "target error reached";
  if (level + 1 >= o.levels) return "maximum levels";
  // Adaptive levels aim at growth x the points; uniform ones have about 4x.
  const double next = (o.mode == Mode::Uniform ? 4.0 : o.growth) * static_cast<double>(points);
  if (next > static_cast<double>(o.max_points))
    return "point budget (the next level would aim at " + std::to_string(std::llround(next)) + " points, max_points " +
           std::to_string(o.max_points) + ")";
  return "";
}

namespace {

// The stopping reason of a level that cannot go on, from a failed step.
std::string failure(int level, const std::string& what) { return "level " + std::to_string(level) + " failed: " + what; }

// Step 1: the level's cloud from its metric field (a surface model's from its 3D field).
void generate_level(LevelResult& r, const core::MetricField* field, const std::shared_ptr<const core::MetricField3>& field3,
                    const AdaptInputs& in) {
  core::Stopwatch clock;
  generator::GeneratorOptions gopt = in.generator;
  gopt.max_points = std::max(gopt.max_points, in.adapt.max_points);
  generator::GeneratedCloud g;
  if (in.model) {
    generator::GeneratedModel m = generator::generate_model(*in.model, field3, gopt);
    for (const auto& e : m.edges3d) g.boundary.push_back({e[0], e[1], m.cloud.uv[e[0]], m.cloud.uv[e[1]]});
    g.cloud = std::move(m.cloud);
    g.quality = std::move(m.quality);
    g.summary = std::move(m.summary);
  } else {
    g = generator::generate(*in.domain, *field, gopt);
  }
  r.t_generate = clock.seconds();
  r.cloud = std::move(g.cloud);
  r.quality = std::move(g.quality);
  r.boundary = std::move(g.boundary);
  r.generator = g.summary;
}

double largest_abs(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m;
}

// Step 2: the solution and its defect-correction error estimate; "" or why it failed. A
// level whose square solve broke down is solved again by least-squares collocation (one
// process; not on a closed surface whose mean is fixed, which that scheme refuses), and
// keeps that solve when its estimate is the smaller.
std::string solve_and_estimate_level(LevelResult& r, const AdaptInputs& in, const solver::SolverOptions& higher) {
  core::Stopwatch clock;
  solver::SolverOptions solve_options = in.solver;
  // Anisotropic levels: least squares wherever auto can take it (docs/adapt.md).
  solve_options.least_squares_preferred = in.adapt.anisotropic_on(in.model != nullptr);
  solver::EstimatedSolution es = solver::solve_and_estimate(r.cloud, in.problem, solve_options, higher);
  if (!es.solution.summary.converged) return failure(r.level, es.solution.summary.message);
  if (!es.estimated) return failure(r.level, "no error estimate: " + es.message);
  double seconds_estimate = es.seconds;
  if (es.solution.summary.collocation_rows == 0 && solver::processes().size == 1 && solve_broke_down(es.solution.u, es.error)) {
    solver::SolverOptions ls = in.solver;
    ls.collocation = solver::Collocation::LeastSquares;
    solver::EstimatedSolution again = solver::solve_and_estimate(r.cloud, in.problem, ls, higher);
    seconds_estimate += again.seconds;
    if (again.solution.summary.converged && again.estimated && largest_abs(again.error) < largest_abs(es.error)) {
      r.square_est_max = largest_abs(es.error);
      es = std::move(again);
    }
  }
  r.t_solve = clock.seconds() - seconds_estimate;
  r.t_estimate = seconds_estimate;
  r.solve = es.solution.summary;
  r.uh = std::move(es.solution.u);
  r.truncation = std::move(es.solution.truncation);
  r.defect_rows_skipped = es.rows_skipped;
  r.defect = std::move(es.defect);
  const std::size_t n = r.cloud.size();
  r.uh_corrected.resize(n);
  r.estimate.resize(n);
  double est2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    r.uh_corrected[i] = r.uh[i] + es.error[i];
    r.estimate[i] = std::abs(es.error[i]);
    r.est_max = std::max(r.est_max, r.estimate[i]);
    est2 += r.estimate[i] * r.estimate[i];
  }
  r.est_rms = std::sqrt(est2 / static_cast<double>(n));
  return "";
}

// Step 3: the true errors and the effectivity, where the exact solution is known.
void measure_errors(LevelResult& r, const AdaptInputs& in) {
  const bool on_surface = in.model != nullptr;
  if (on_surface ? !in.problem.surface.exact : !in.problem.exact) return;
  const std::size_t n = r.cloud.size();
  r.exact.resize(n);
  core::parallel_for(0, n, in.problem.thread_safe, [&](std::size_t i) {
    r.exact[i] = on_surface ? in.problem.surface.exact(r.cloud.xyz[i]) : in.problem.exact(r.cloud.uv[i]);
  });
  const solver::ErrorNorms e = solver::error_norms(r.uh, r.exact);
  r.err_max = e.max_abs;
  r.err_rms = e.rms_abs;
  const double err = in.adapt.norm == Norm::Max ? r.err_max : r.err_rms;
  const double est = in.adapt.norm == Norm::Max ? r.est_max : r.est_rms;
  r.effectivity = err > 0.0 ? est / err : 0.0;
}

// The one line a completed level prints.
std::string level_line(const LevelResult& r, bool exact_known) {
  char err[48] = "";
  if (exact_known) std::snprintf(err, sizeof err, ", err_max %.3e", r.err_max);
  char line[320];
  std::snprintf(line, sizeof line,
                "level %d: %zu points, est_max %.3e%s, alpha_1.1 %.3f, %.2f s (generate %.2f, solve %.2f, estimate %.2f, fit %.2f)",
                r.level, r.cloud.size(), r.est_max, err, r.generator.final_pass().quality.alpha_r, r.t_total, r.t_generate, r.t_solve,
                r.t_estimate, r.t_fit);
  if (!r.rescued()) return line;
  char rescue[160];
  std::snprintf(rescue, sizeof rescue, "; the square solve broke down (est_max %.3e), re-solved by least-squares collocation",
                r.square_est_max);
  return std::string(line) + rescue;
}

}  // namespace

// The loop, in the manner of MFEM's ex6 and deal.II's step-6: for each level, generate,
// solve and estimate, measure, write (on_level), stop test, next metrics.
bool solve_broke_down(const std::vector<double>& uh, const std::vector<double>& error) {
  if (uh.empty()) return false;
  const auto [lo, hi] = std::minmax_element(uh.begin(), uh.end());
  return largest_abs(error) > kBreakdown * (*hi - *lo);
}

AdaptResult run_adaptive(const AdaptInputs& in, const std::function<void(const LevelResult&)>& on_level,
                         const std::function<void(const std::string&)>& log) {
  const std::string invalid = in.adapt.validate(in.solver.basis);
  MFP_CHECK(invalid.empty(), "AdaptOptions: " + invalid);
  const AdaptOptions& o = in.adapt;
  const bool on_surface = in.model != nullptr;
  MFP_CHECK(on_surface ? in.initial3 != nullptr : in.domain != nullptr && in.initial != nullptr, "AdaptInputs: no geometry or metric");
  const double size = on_surface ? generator::model_size(*in.model) : in.domain->size();
  // The area the next metrics' count spreads over: the domain's; on a surface the sum of the
  // nodes' areas (next_metrics with 0).
  const double area = on_surface ? 0.0 : in.domain->area();
  const double h_min = o.h_min > 0.0 ? o.h_min : 1e-9 * size;
  const double h_max = o.h_max > 0.0 ? o.h_max : 0.1 * size;
  AdaptResult result;
  result.levels = in.first_level;
  solver::SolverOptions higher = in.solver;
  // The defect's operator is applied, never inverted: wide weights on large stencils make it
  // the most accurate (docs/adapt.md, "The error estimate").
  higher.basis = o.estimate_operator_basis(in.solver.basis);
  higher.stencil_size = std::max(in.solver.stencil(), o.estimate_operator_stencil(in.solver.basis));
  higher.weight_width = 0.3;
  higher.area_weights = o.estimate_area_weights;
  const bool exact_known = on_surface ? static_cast<bool>(in.problem.surface.exact) : static_cast<bool>(in.problem.exact);
  auto phase = [&](int level, const char* name) {
    if (in.on_phase) in.on_phase(level, name);
  };
  auto field_of = [&](int level) -> std::shared_ptr<const core::MetricField> {
    if (o.mode == Mode::Uniform) return level == 0 ? in.initial : std::make_shared<ScaledField>(in.initial, std::pow(4.0, level));
    return in.first_field && level == in.first_level ? in.first_field : in.initial;
  };
  auto field3_of = [&](int level) -> std::shared_ptr<const core::MetricField3> {
    if (o.mode == Mode::Uniform) return level == 0 ? in.initial3 : std::make_shared<ScaledField3>(in.initial3, std::pow(4.0, level));
    return in.first_field3 && level == in.first_level ? in.first_field3 : in.initial3;
  };
  std::shared_ptr<const core::MetricField> field = on_surface ? nullptr : field_of(in.first_level);
  std::shared_ptr<const core::MetricField3> field3 = on_surface ? field3_of(in.first_level) : nullptr;
  core::Stopwatch run_clock;
  double last_seconds = 0.0;

  for (int level = in.first_level; level < o.levels; ++level) {
    if (o.time_limit > 0.0 && level > in.first_level) {
      // The next level costs about its point ratio times the last one.
      const double predicted = last_seconds * (o.mode == Mode::Uniform ? 4.0 : o.growth);
      if (solver::any_process(run_clock.seconds() + predicted > o.time_limit)) {
        result.stop_reason = "time limit (" + std::to_string(std::llround(run_clock.seconds())) +
                             " s so far, the next level would take about " + std::to_string(std::llround(predicted)) +
                             " s more; adapt.time_limit = " + std::to_string(std::llround(o.time_limit)) + " s)";
        break;
      }
    }
    core::Stopwatch total;
    LevelResult r;
    r.level = level;

    // 1. Generate.
    phase(level, "generate");
    generate_level(r, field.get(), field3, in);
    if (r.cloud.size() > o.max_points && level > 0) {
      result.stop_reason = "point budget (level " + std::to_string(level) + " would have " + std::to_string(r.cloud.size()) +
                           " points, max_points " + std::to_string(o.max_points) + ")";
      break;
    }

    // 2. Solve and estimate; 3. measure against the exact solution.
    phase(level, "solve");
    if (const std::string failed = solve_and_estimate_level(r, in, higher); !failed.empty()) {
      result.stop_reason = failed;
      result.failed = true;
      break;
    }
    core::Stopwatch clock;
    measure_errors(r, in);
    const std::string stop =
        stop_after(o, level, r.cloud.size(), headline_error(o, exact_known, r.err_max, r.err_rms, r.est_max, r.est_rms));

    // 4. The next level's metrics (unless this level is the last).
    if (stop.empty() && o.mode == Mode::Adaptive) {
      phase(level, "estimate");
      const std::vector<double>& values = o.estimator == Estimator::Exact && exact_known ? r.exact : r.uh_corrected;
      NextMetrics next = next_metrics(r.cloud, values, r.defect, o, area, h_min, h_max, solver::basis_degree(in.solver.basis),
                                      [&](const char* name) { phase(level, name); });
      r.t_estimate += clock.seconds() - next.seconds_fit;
      r.t_fit = next.seconds_fit;
      r.fit = next.fit;
      if (!r.fit.usable) {
        result.stop_reason = failure(level, "the metric fit failed: " + r.fit.message);
        result.failed = true;
        break;
      }
      r.next = std::move(next.metrics);
      r.next3 = std::move(next.metrics3);
      r.anisotropic_nodes = next.anisotropic_nodes;
      r.max_stretch = next.max_stretch;
    } else {
      r.t_estimate += clock.seconds();
    }
    r.t_total = total.seconds();

    // 5. Write the level, then the stop test.
    on_level(r);
    result.levels = level + 1;
    last_seconds = r.t_total;
    log(level_line(r, exact_known));
    if (!stop.empty()) {
      result.stop_reason = stop;
      break;
    }
    if (on_surface)
      field3 = o.mode == Mode::Uniform ? field3_of(level + 1)
                                       : std::make_shared<core::SmoothBackgroundMesh3>(r.cloud.xyz, std::vector<core::Matrix3>(r.next3));
    else
      field = o.mode == Mode::Uniform ? field_of(level + 1)
                                      : std::make_shared<core::SmoothBackgroundMesh>(r.cloud.uv, std::vector<core::Metric2>(r.next));
  }
  if (result.stop_reason.empty()) result.stop_reason = "maximum levels";
  return result;
}

}  // namespace mfp::adapt
