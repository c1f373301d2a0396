// Generate(): the paper's hierarchy and refinement sequence (docs/algorithm.md, sections 3-8).
#include "mfp/generator/generator.hpp"

#include "mfp/core/error.hpp"
#include "mfp/generator/boundary.hpp"
#include "phases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace mfp::generator {

using core::Stopwatch;

std::string GeneratorOptions::validate() const {
  std::ostringstream out;
  if (refinements < 1) out << "refinements = " << refinements << " must be >= 1";
  else if (smoothing_sweeps < 0) out << "smoothing_sweeps = " << smoothing_sweeps << " must be >= 0";
  else if (max_points < 1) out << "max_points = " << max_points << " must be >= 1";
  else if (!(measure_r > 0.0)) out << "measure_r = " << measure_r << " must be > 0";
  else if (!(smoothing_r > 0.0)) out << "smoothing_r = " << smoothing_r << " must be > 0";
  else if (!(insertion_stop_fraction >= 0.0 && insertion_stop_fraction < 1.0))
    out << "insertion_stop_fraction = " << insertion_stop_fraction << " must be in [0, 1)";
  else if (max_insertion_passes < 1) out << "max_insertion_passes = " << max_insertion_passes << " must be >= 1";
  else if (offset_stop_after < 0) out << "offset_stop_after = " << offset_stop_after << " must be >= 0";
  else if (!(deletion_distance > 0.0 && deletion_distance < 1.0))
    out << "deletion_distance = " << deletion_distance << " must be in (0, 1)";
  else if (!(insertion_distance >= deletion_distance && insertion_distance < 1.0))
    out << "insertion_distance = " << insertion_distance << " must be in [deletion_distance, 1)";
  else if (!(separation == 0.0 || (separation >= insertion_distance && separation < 1.0)))
    out << "separation = " << separation << " must be 0 or in [insertion_distance, 1)";
  return out.str();
}

std::string GeneratorSummary::brief_report() const {
  const GeneratorPass& p = final_pass();
  char buf[256];
  std::snprintf(buf, sizeof buf, "generate: %zu points (%zu boundary, %zu interior) in %.2f s, alpha_%.3g %.3f, NC_%.3g in [2,6] %.0f%%",
                p.control + p.boundary + p.interior, p.control + p.boundary, p.interior, seconds, p.quality.r, p.quality.alpha_r,
                p.quality.r, 100.0 * p.quality.fraction_nc_2_6);
  return buf;
}

namespace {

struct Integrator {
  const Domain& domain;
  const core::MetricField& field;
  long budget;
  double density(const Vec2& p) {
    --budget;
    return domain.contains(p) ? std::sqrt(field.at(p).det()) : 0.0;
  }
  // Integral over the box, given its centre value, refined where the centre rule and the
  // four-quadrant rule disagree by more than tol. A child's tolerance is half its parent's
  // (not a quarter, its share of the area): along the domain's boundary the density jumps,
  // so a cell's disagreement shrinks only with its area, and area-share tolerances would
  // refine every boundary cell to the depth limit (2^14 cells per base cell side, the whole
  // budget of 400000 evaluations on a small domain with a tiny hole). With halved tolerances
  // the boundary cells of depth d carry an error ~ 2^-d of the total.
  double cell(const core::Box2& box, double center_value, double tol, int depth) {
    const Vec2 h = 0.25 * box.size();
    const Vec2 c = 0.5 * (box.lo + box.hi);
    const double area = box.size().x() * box.size().y();
    const Vec2 offsets[4] = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {-h.x(), h.y()}, {h.x(), h.y()}};
    double values[4];
    double children = 0.0;
    for (int k = 0; k < 4; ++k) {
      values[k] = density(c + offsets[k]);
      children += 0.25 * area * values[k];
    }
    const double parent = area * center_value;
    if (depth >= 14 || budget <= 0 || std::abs(children - parent) <= tol + 0.02 * children) return children;
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Vec2 q = c + offsets[k];
      sum += cell(core::Box2::around(q, h.x(), h.y()), values[k], 0.5 * tol, depth + 1);
    }
    return sum;
  }
};

}  // namespace

double estimate_ideal_count(const Domain& domain, const core::MetricField& field, long* evaluations) {
  const core::Box2 b = domain.bounds();
  constexpr int kBase = 32;
  constexpr long kBudget = 400'000;
  Integrator integ{domain, field, kBudget};
  const Vec2 step = b.size() / kBase;
  std::vector<double> centers(kBase * kBase);
  double coarse = 0.0;
  for (int j = 0; j < kBase; ++j)
    for (int i = 0; i < kBase; ++i) {
      const Vec2 c(b.lo.x() + (i + 0.5) * step.x(), b.lo.y() + (j + 0.5) * step.y());
      centers[j * kBase + i] = integ.density(c);
      coarse += centers[j * kBase + i] * step.x() * step.y();
    }
  const double tol = 1e-3 * coarse / (kBase * kBase) + 1e-3;
  double total = 0.0;
  for (int j = 0; j < kBase; ++j)
    for (int i = 0; i < kBase; ++i) {
      const Vec2 c(b.lo.x() + (i + 0.5) * step.x(), b.lo.y() + (j + 0.5) * step.y());
      total += integ.cell(core::Box2::around(c, 0.5 * step.x(), 0.5 * step.y()), centers[j * kBase + i], tol, 0);
    }
  if (evaluations != nullptr) *evaluations = kBudget - integ.budget;
  return total;
}

namespace detail {

PassResult fill_domain(BoundaryNodes boundary, const core::Box2& domain_bounds, double domain_size, const core::MetricField& field,
                       const GeneratorOptions& options) {
  PassResult out;
  GeneratorPass& pass = out.pass;
  Stopwatch clock;
  pass.control = boundary.cloud.count(core::NodeKind::Control);
  pass.boundary = boundary.cloud.count(core::NodeKind::Boundary);

  const core::Box2 bounds = domain_bounds.inflated(1e-3 * domain_size);
  const std::size_t max_nodes = 4 * options.max_points + boundary.cloud.size() + 1000;
  WorkCloud work(boundary, field, bounds, max_nodes);

  pass.offset_created = offset_boundary(work, boundary.loops, options.offset_stop_after, options.insertion_distance);
  pass.times.add("offsetting", clock.seconds());
  clock.restart();
  pass.deleted = delete_close_nodes(work, options.deletion_distance);
  pass.times.add("deletion", clock.seconds());
  clock.restart();
  pass.inserted =
      insert_nodes(work, options.insertion_distance, options.insertion_stop_fraction, options.max_insertion_passes, pass.insertion_passes);
  const bool separate = options.separation > 0.0;
  if (separate) {
    // Separation: the pairs insertion left closer than `separation` lose a node, and the
    // gaps (those, and the ones the four candidates could not reach) are filled.
    pass.times.add("insertion", clock.seconds());
    clock.restart();
    pass.separated = delete_close_nodes(work, options.separation);
    pass.gap_filled = fill_gaps(work, options.separation, options.max_insertion_passes);
  }
  work.compact_in_space_order();
  pass.times.add(separate ? "separation" : "insertion", clock.seconds());
  clock.restart();
  const double smoothing_limit = separate ? options.separation : options.deletion_distance;
  std::vector<int> moved;
  pass.smoothing_moves = smooth_points(work, options.smoothing_r, options.smoothing_sweeps, smoothing_limit, ~std::uint64_t{0}, &moved);
  pass.times.add("smoothing", clock.seconds());
  if (separate && options.smoothing_sweeps > 0) {
    // The gaps that smoothing opened (next to the nodes it moved), filled; then two sweeps of
    // smoothing that test only the nodes whose neighbourhood changed since.
    clock.restart();
    const std::uint64_t before = work.index_version();
    const std::size_t filled = fill_gaps(work, options.separation, options.max_insertion_passes, &moved);
    pass.gap_filled += filled;
    if (filled > 0)
      pass.smoothing_moves += smooth_points(work, options.smoothing_r, std::min(2, options.smoothing_sweeps), smoothing_limit, before);
    pass.times.add("gap_filling", clock.seconds());
  }

  clock.restart();
  out.cloud = work.extract(boundary.cloud);
  pass.interior = out.cloud.size() - boundary.cloud.size();
  out.quality = measure_quality(out.cloud, boundary.segments, options.measure_r);
  pass.quality = summarize_quality(out.cloud, out.quality);
  pass.times.add("quality", clock.seconds());
  out.boundary = std::move(boundary.segments);
  return out;
}

}  // namespace detail

namespace {

using detail::PassResult;

PassResult run_pass(const Domain& domain, const core::MetricField& field, const GeneratorOptions& options) {
  Stopwatch clock;
  BoundaryNodes boundary = discretize_boundary(domain, field, nullptr, options.max_points);
  const double boundary_seconds = clock.seconds();
  PassResult out = detail::fill_domain(std::move(boundary), domain.bounds(), domain.size(), field, options);
  out.pass.times.phases.insert(out.pass.times.phases.begin(), {"boundary", boundary_seconds});
  return out;
}

std::unique_ptr<core::BackgroundMesh> sample_background(const std::vector<Vec2>& points, const core::MetricField& spec) {
  std::vector<core::Metric2> metrics;
  metrics.reserve(points.size());
  for (const Vec2& p : points) metrics.push_back(spec.at(p));
  return std::make_unique<core::BackgroundMesh>(points, std::move(metrics));
}

}  // namespace

void check_point_budget(double ideal, std::size_t max_points, const char* over) {
  if (ideal <= static_cast<double>(max_points)) return;
  std::ostringstream msg;
  if (!std::isfinite(ideal)) {
    msg << "the metric's integral of sqrt(det M) over " << over << " is " << ideal << " (the metric is not finite somewhere)";
    throw core::InputError({"", 0, 0, "metric"}, msg.str());
  }
  msg << "the metric asks for about " << std::llround(ideal) << " points (integral of sqrt(det M) over " << over
      << "), more than generator.max_points = " << max_points;
  throw core::InputError({"", 0, 0, "generator.max_points"}, msg.str());
}

GeneratedCloud generate(const Domain& domain, const core::MetricField& spec, const GeneratorOptions& options) {
  const std::string invalid = options.validate();
  MFP_CHECK(invalid.empty(), "GeneratorOptions: " + invalid);
  Stopwatch total;
  GeneratedCloud out;
  Stopwatch clock;
  out.summary.ideal_count = estimate_ideal_count(domain, spec);
  const double estimate_seconds = clock.seconds();
  check_point_budget(out.summary.ideal_count, options.max_points, "the domain");

  // The paper's sequence: pass 1 on the boundary nodes as background, pass k on the cloud of
  // pass k-1, each with the spec sampled at its nodes. A given background mesh is the
  // background of every pass.
  const bool fixed_background = dynamic_cast<const core::BackgroundMesh*>(&spec) != nullptr;
  std::unique_ptr<core::BackgroundMesh> background;
  const core::MetricField* field = &spec;
  if (options.refinements > 1 && !fixed_background) {
    background = sample_background(discretize_boundary(domain, spec, nullptr, options.max_points).cloud.uv, spec);
    field = background.get();
  }
  for (int k = 1; k <= options.refinements; ++k) {
    PassResult r = run_pass(domain, *field, options);
    if (k == 1) r.pass.times.phases.insert(r.pass.times.phases.begin(), {"estimate", estimate_seconds});
    out.summary.passes.push_back(std::move(r.pass));
    out.cloud = std::move(r.cloud);
    out.quality = std::move(r.quality);
    out.boundary = std::move(r.boundary);
    if (k < options.refinements && !fixed_background) {
      background = sample_background(out.cloud.uv, spec);
      field = background.get();
    }
  }
  out.summary.seconds = total.seconds();
  return out;
}

}  // namespace mfp::generator
