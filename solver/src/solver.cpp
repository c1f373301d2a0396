#include "mfp/solver/solver.hpp"

#include "mfp/core/allocator.hpp"
#include "mfp/core/error.hpp"
#include "mfp/core/parallel.hpp"
#include "mfp/solver/processes.hpp"
#include "mfp/solver/shape_functions.hpp"
#include "mfp/solver/stencil.hpp"

#include "corner_singularities.hpp"
#include "linear_solver.hpp"
#include "source.hpp"

#include <Eigen/Sparse>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mfp::solver {

using core::InputError;
using core::NodeKind;
using core::Stopwatch;

ErrorNorms error_norms(const std::vector<double>& uh, const std::vector<double>& exact) {
  ErrorNorms e;
  double sum2 = 0.0, ref2 = 0.0, ref_max = 0.0;
  for (std::size_t i = 0; i < uh.size(); ++i) {
    const double d = std::abs(uh[i] - exact[i]);
    e.max_abs = std::max(e.max_abs, d);
    sum2 += d * d;
    ref2 += exact[i] * exact[i];
    ref_max = std::max(ref_max, std::abs(exact[i]));
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, uh.size()));
  e.rms_abs = std::sqrt(sum2 / n);
  e.max_rel = ref_max > 0.0 ? e.max_abs / ref_max : e.max_abs;
  e.rms_rel = ref2 > 0.0 ? std::sqrt(sum2 / ref2) : e.rms_abs;
  return e;
}

std::string SolveSummary::brief_report() const {
  char buf[400];
  std::snprintf(buf, sizeof buf, "solve: %zu nodes, stencils %d-%d (mean %.1f, %zu enlarged), %s %s, residual %.1e%s in %.2f s%s", nodes,
                stencil_min, stencil_max, stencil_mean, stencils_enlarged, linear_solver.c_str(), converged ? "converged" : "FAILED",
                residual, iterations > 0 ? (", " + std::to_string(iterations) + " iterations").c_str() : "", times.total(),
                ranks > 1 ? (" on " + std::to_string(ranks) + " processes").c_str() : "");
  std::string out = buf;
  if (collocation_rows > 0) out += "; least squares over " + std::to_string(collocation_rows) + " rows";
  if (enriched_rows > 0)
    out += "; " + std::to_string(enriched_rows) + " rows enriched at " + std::to_string(singular_corners) + " corner" +
           (singular_corners == 1 ? "" : "s");
  if (mean_fixed) {
    char mean[120];
    std::snprintf(mean, sizeof mean, "; u is defined up to a constant: its mean is fixed to %.6g", mean_value);
    out += mean;
  }
  return out;
}

namespace {

std::string at(const core::PointCloud& c, std::size_t i) {
  std::ostringstream out;
  out.precision(10);
  out << " at node " << i << " (x, y) = (" << c.uv[i].x() << ", " << c.uv[i].y() << ")";
  return out.str();
}

double sample(const ScalarFunction& f, const Vec2& p) { return f ? f(p) : 0.0; }

// xi(Pe) = coth(Pe) - 1/Pe, the optimal upwind function.
double upwind_function(double pe) {
  if (pe < 1e-3) return pe / 3.0;
  if (pe > 30.0) return 1.0 - 1.0 / pe;
  return 1.0 / std::tanh(pe) - 1.0 / pe;
}

// The condition a node carries: none (an interior node, the PDE only) or its curve's.
enum class NodeBc : unsigned char { Interior, Dirichlet, Neumann, Robin };

constexpr NodeBc node_bc(BcType t) {
  return t == BcType::Dirichlet ? NodeBc::Dirichlet : t == BcType::Neumann ? NodeBc::Neumann : NodeBc::Robin;
}

struct NodeData {
  std::vector<double> k, ax, ay, c, g, alpha;
  // The source: what the PDE rows collocate (load) and what the defect compares with
  // (detail::NodeSources).
  std::vector<double> load, f;
  std::vector<NodeBc> bc;
  std::size_t unresolved_sources = 0;  // interior nodes where f is not resolved at their scale
  // A closed surface without reaction: sum_i w_i u_i = mean_target sum_i w_i, with the
  // nodes' areas w_i = det(M_i)^(-1/2), through a Lagrange multiplier (the last unknown).
  bool mean_fixed = false;
  double mean_target = 0.0;
  std::vector<double> mean_weight;
  // Whether row i has a convective term.
  bool convects(std::size_t i) const { return ax[i] != 0.0 || ay[i] != 0.0; }
};

// The condition node i carries: of its curve and, at a joint, the curve before it (not the
// model edges inside a surface), the one with the strongest condition (Dirichlet, then Robin,
// then Neumann); condition[c] is curve c's. A curve without one is bad input; nullptr when
// the node has no curve.
const CurveCondition* node_condition(const core::PointCloud& cloud, std::size_t i, const std::vector<const CurveCondition*>& condition,
                                     const Problem& problem) {
  auto rank = [](BcType t) { return t == BcType::Dirichlet ? 0 : (t == BcType::Robin ? 1 : 2); };
  const CurveCondition* chosen = nullptr;
  for (int curve : {cloud.curve[i], cloud.curve_prev[i]}) {
    if (curve < 0 || (!cloud.curve_inside.empty() && cloud.curve_inside[static_cast<std::size_t>(curve)])) continue;
    const CurveCondition* cond = static_cast<std::size_t>(curve) < condition.size() ? condition[static_cast<std::size_t>(curve)] : nullptr;
    if (cond == nullptr)
      throw InputError(problem.where.child("boundary"), "boundary curve '" + cloud.curve_names[curve] + "' has no condition");
    if (!chosen || rank(cond->type) < rank(chosen->type)) chosen = cond;
  }
  return chosen;
}

std::string at_space(const core::PointCloud& c, std::size_t i) {
  std::ostringstream out;
  out.precision(10);
  out << " at node " << i << " (x, y, z) = (" << c.xyz[i].x() << ", " << c.xyz[i].y() << ", " << c.xyz[i].z() << ")";
  return out.str();
}

// The problem at the nodes of a surface cloud (Problem::surface): Dirichlet conditions on
// the nodes that bound the surface, the velocity's tangential part in each node's tangent
// basis, the point rule for the source; a closed surface without reaction gets the mean of
// u fixed, to the exact solution's where one is given, else to zero.
NodeData sample_on_surface(const core::PointCloud& cloud, const Problem& problem, const StencilBuilder& stencils) {
  const std::size_t n = cloud.size();
  const SurfaceData& sd = problem.surface;
  NodeData d;
  for (auto* v : {&d.k, &d.ax, &d.ay, &d.c, &d.f, &d.g, &d.alpha}) v->assign(n, 0.0);
  d.bc.assign(n, NodeBc::Interior);
  auto value = [](const SpaceFunction& f, const Vec3& x, double otherwise) { return f ? f(x) : otherwise; };
  // The condition of each curve of this cloud, by name.
  std::vector<const CurveCondition*> condition(cloud.curve_names.size(), nullptr);
  for (std::size_t k = 0; k < problem.condition_names.size() && k < problem.conditions.size(); ++k)
    for (std::size_t c = 0; c < cloud.curve_names.size(); ++c)
      if (cloud.curve_names[c] == problem.condition_names[k] && problem.conditions[k]) condition[c] = &*problem.conditions[k];
  bool any_fixing = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = cloud.xyz[i];
    d.k[i] = value(sd.diffusion, x, 1.0);
    if (!(d.k[i] > 0.0)) {
      std::ostringstream msg;
      msg << "diffusion k = " << d.k[i] << " must be > 0" << at_space(cloud, i);
      throw InputError(problem.diffusion_where, msg.str());
    }
    if (stencils.on_boundary(static_cast<int>(i))) {
      const CurveCondition* chosen = node_condition(cloud, i, condition, problem);
      MFP_CHECK(chosen != nullptr, "a boundary node of the surface without a boundary curve");
      MFP_CHECK(static_cast<bool>(chosen->value_in_space), "a condition on a surface model needs its value in space");
      d.bc[i] = node_bc(chosen->type);
      d.g[i] = chosen->value_in_space(x, stencils.in_space(static_cast<int>(i), stencils.conormal(static_cast<int>(i))));
      if (chosen->type == BcType::Robin) d.alpha[i] = chosen->alpha_in_space(x);
      if (chosen->type != BcType::Neumann) any_fixing = true;
      if (chosen->type == BcType::Dirichlet) {
        try {
          d.f[i] = value(sd.source, x, 0.0);
        } catch (const InputError&) {
          d.f[i] = std::numeric_limits<double>::quiet_NaN();
        }
        continue;
      }
    }
    const Vec3 a(value(sd.velocity_x, x, 0.0), value(sd.velocity_y, x, 0.0), value(sd.velocity_z, x, 0.0));
    const Vec2 at = stencils.tangent_components(static_cast<int>(i), a);
    d.ax[i] = at.x();
    d.ay[i] = at.y();
    d.c[i] = value(sd.reaction, x, 0.0);
    d.f[i] = value(sd.source, x, 0.0);
    if (d.c[i] != 0.0) any_fixing = true;
  }
  if (!any_fixing) {
    d.mean_fixed = true;
    d.mean_weight.resize(n);
    double sum_w = 0.0, sum_wu = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      d.mean_weight[i] = 1.0 / std::sqrt(stencils.metric(static_cast<int>(i)).det());
      sum_w += d.mean_weight[i];
      if (sd.exact) sum_wu += d.mean_weight[i] * sd.exact(cloud.xyz[i]);
    }
    d.mean_target = sum_wu / sum_w;
  }
  d.load = d.f;
  return d;
}

// The problem at the nodes. k is sampled everywhere (its gradient enters the PDE rows); the
// velocity, the reaction and the source only where the PDE is collocated (interior nodes and
// flux-condition nodes). At a Dirichlet node the source is sampled for the streamline term
// of its neighbours, and may be non-finite there (a source singular on a Dirichlet boundary,
// as in Mitchell's boundary line singularity): it is then marked NaN, and only a row that
// needs it refuses (assemble_rows).
// The source then becomes the node's load (detail::node_sources).
NodeData sample_problem(const core::PointCloud& cloud, const Problem& problem, const StencilBuilder& stencils, SourceRule rule) {
  if (stencils.on_surface()) return sample_on_surface(cloud, problem, stencils);
  const std::size_t n = cloud.size();
  NodeData d;
  for (auto* v : {&d.k, &d.ax, &d.ay, &d.c, &d.f, &d.g, &d.alpha}) v->assign(n, 0.0);
  d.bc.assign(n, NodeBc::Interior);
  std::vector<const CurveCondition*> condition(cloud.curve_names.size(), nullptr);
  for (std::size_t c = 0; c < condition.size() && c < problem.conditions.size(); ++c)
    if (problem.conditions[c]) condition[c] = &*problem.conditions[c];
  // Node by node (in parallel when the problem's functions allow it; a refusal is the first
  // node's, as in order).
  core::parallel_for(0, n, problem.thread_safe, [&](std::size_t i) {
    const Vec2& p = cloud.uv[i];
    d.k[i] = problem.diffusion ? problem.diffusion(p) : 1.0;
    if (!(d.k[i] > 0.0)) {
      std::ostringstream msg;
      msg << "diffusion k = " << d.k[i] << " must be > 0" << at(cloud, i);
      throw InputError(problem.diffusion_where, msg.str());
    }
    if (cloud.kind[i] != NodeKind::Interior) {
      const CurveCondition* chosen = node_condition(cloud, i, condition, problem);
      MFP_CHECK(chosen != nullptr, "a boundary node without a curve");
      d.bc[i] = node_bc(chosen->type);
      d.g[i] = chosen->value(p, cloud.normal[i]);
      if (chosen->type == BcType::Robin) d.alpha[i] = chosen->alpha(p);
    }
    if (d.bc[i] == NodeBc::Dirichlet) {
      try {
        d.f[i] = sample(problem.source, p);
      } catch (const InputError&) {
        d.f[i] = std::numeric_limits<double>::quiet_NaN();
      }
      if (!std::isfinite(d.f[i])) d.f[i] = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    d.ax[i] = sample(problem.velocity_x, p);
    d.ay[i] = sample(problem.velocity_y, p);
    d.c[i] = sample(problem.reaction, p);
    d.f[i] = sample(problem.source, p);
  });
  // A Dirichlet or Robin node, or a reaction, fixes the solution.
  bool any_fixing = false;
  for (std::size_t i = 0; i < n && !any_fixing; ++i) any_fixing = d.bc[i] == NodeBc::Dirichlet || d.bc[i] == NodeBc::Robin || d.c[i] != 0.0;
  if (!any_fixing)
    throw InputError(problem.where.child("boundary"),
                     "only Neumann conditions and no reaction: the solution is defined up to a constant; "
                     "give a Dirichlet or Robin condition on some curve");
  detail::NodeSources sources = detail::node_sources(cloud, stencils, problem.source, d.f, rule, problem.thread_safe);
  d.load = std::move(sources.load);
  d.f = std::move(sources.defect);
  d.unresolved_sources = sources.unresolved;
  return d;
}

// The assembled collocation system. Each stored row is the PDE's (or the condition's) row
// times scale(r), so that its largest entry is 1.
struct System {
  Eigen::SparseMatrix<double> A;
  Eigen::VectorXd rhs, scale;
  std::vector<char> fixed;         // Dirichlet rows (u_i = g_i)
  std::vector<char> failed;        // rows whose stencil stayed rank deficient (left empty)
  std::vector<char> corner_value;  // a flux corner's row u_0 = its fit's value (no PDE there)
  int n_nodes = 0, n_unknowns = 0;
  // The rows this process assembled (all of them in one process; the others are empty).
  detail::Partition part;
  NodeData data;  // the problem at the nodes, for a second assembly on the same cloud
  // Least-squares collocation (SolverOptions::collocation): the overdetermined rows over the
  // free unknowns (the Dirichlet values eliminated), each row of B from this system's rows
  // (origin second = false) or, weighted, from the PDE rows of a second assembly on larger
  // stencils; the normal matrix B^T B is what the linear solver factorises.
  struct LeastSquares {
    Eigen::SparseMatrix<double, Eigen::RowMajor> B;
    std::vector<std::pair<bool, int>> origin;  // per row of B: (from the second assembly, its row)
    double weight = 0.0;                       // of the second assembly's rows
    Eigen::VectorXd second_scale, second_rhs;  // the second assembly's row scales and right-hand sides
    Eigen::VectorXd fixed_part;                // per row of B: the eliminated Dirichlet values' part of its rhs
    std::vector<int> unknown_of;               // free index -> unknown
    Eigen::VectorXd fixed_value;               // per unknown: its Dirichlet value (0 when free)
    Eigen::SparseMatrix<double> normal;        // B^T B, which the linear solver reads on every solve
  };
  std::optional<LeastSquares> ls;
};

// The assembly of the collocation system as steps on one working state: sample the problem
// at the nodes, add ghost nodes for flux conditions, build the stencils, choose each row's
// shape functions (the weight-width search), check them, then assemble the rows and the
// matrix. Each step is timed into the summary.
class Assembly {
 public:
  Assembly(const core::PointCloud& cloud_, const Problem& problem_, const SolverOptions& options_, SolveSummary& summary)
      : cloud(cloud_),
        problem(problem_),
        options(options_),
        s(summary),
        n_nodes(static_cast<int>(cloud_.size())),
        m(options_.basis_size()) {}

  // The coefficients, sources and conditions at every node (`given`: already sampled for
  // this cloud and problem by the solve's assembly, for the defect's, whose rows then take
  // the defect's source instead of the load: NodeData).
  void sample(const NodeData* given) {
    Stopwatch clock;
    builder.emplace(cloud);
    s.times.add("stencils", clock.seconds());
    clock.restart();
    d = given ? *given : sample_problem(cloud, problem, *builder, options.source);
    if (given) d.load = d.f;
    s.source_means = d.unresolved_sources;
    s.mean_fixed = d.mean_fixed;
    s.mean_value = d.mean_target;
    s.source = options.source;
    find_singular_corners();
    s.times.add("coefficients", clock.seconds());
  }

  // The corners whose singular functions the rows near them fit (flat domains; the
  // condition of each curve from its nodes').
  void find_singular_corners() {
    corners.clear();
    if (!options.corner_singularities || builder->on_surface()) return;
    std::vector<detail::EdgeCondition> by_curve(cloud.curve_names.size(), detail::EdgeCondition::None);
    for (int i = 0; i < n_nodes; ++i) {
      if (cloud.kind[i] != core::NodeKind::Boundary || cloud.curve[i] < 0) continue;
      by_curve[static_cast<std::size_t>(cloud.curve[i])] = d.bc[i] == NodeBc::Dirichlet ? detail::EdgeCondition::Dirichlet
                                                           : d.bc[i] == NodeBc::Neumann ? detail::EdgeCondition::Flux
                                                                                        : detail::EdgeCondition::None;
    }
    corners = detail::singular_corners(cloud, by_curve);
    s.singular_corners = corners.size();
    // A flux condition at a singular corner's own node: neither the PDE nor the normal
    // derivative exists there; the node's row is the enriched fit's value of its neighbours.
    corner_of.assign(n_nodes, nullptr);
    for (const detail::SingularCorner& c : corners)
      if (d.bc[c.node] == NodeBc::Neumann || d.bc[c.node] == NodeBc::Robin) corner_of[c.node] = &c;
  }

  // The corners within whose radius node i lies: its fits take their singular functions
  // too, and are then exact for them.
  std::vector<const detail::SingularCorner*> corners_near(int i) const {
    std::vector<const detail::SingularCorner*> near;
    for (const detail::SingularCorner& c : corners) {
      const double r = (in_frame(i, i) - c.at).norm();
      if (r > 0.0 && r <= c.radius) near.push_back(&c);
    }
    return near;
  }

  // Flux conditions (Neumann, Robin) get a ghost node one metric unit outside along the
  // normal: the boundary node then carries two equations, the PDE (on a stencil that the
  // ghost makes two-sided) and the condition, and the ghost's value is the extra unknown.
  void add_ghosts() {
    ghost_of.assign(n_nodes, -1);
    for (int i = 0; i < n_nodes; ++i) {
      if ((d.bc[i] == NodeBc::Neumann || d.bc[i] == NodeBc::Robin) && !at_flux_corner(i)) {
        // On a surface the ghost stands in its node's tangent plane (only its node's stencil
        // takes it), along the conormal.
        const Vec2 nrm = normal_of(i);
        ghost_of[i] = n_nodes + static_cast<int>(ghost_pos.size());
        ghost_pos.push_back(builder->local(i, i) + nrm / builder->metric(i).length(nrm));
        ghost_owner.push_back(i);
      }
    }
    n_unknowns = n_nodes + static_cast<int>(ghost_pos.size()) + (d.mean_fixed ? 1 : 0);
    // Across K processes, process k assembles the rows of nodes [k n / K, (k + 1) n / K) and
    // of their ghosts.
    const Processes procs = processes();
    part.rank = procs.rank;
    part.size = procs.size;
    auto block_start = [&](int k) { return static_cast<int>(static_cast<long long>(n_nodes) * k / procs.size); };
    first = block_start(procs.rank);
    last = block_start(procs.rank + 1);
    if (procs.size > 1) {
      part.rank_of.assign(n_unknowns, 0);
      for (int k = 0; k < procs.size; ++k) std::fill(part.rank_of.begin() + block_start(k), part.rank_of.begin() + block_start(k + 1), k);
      for (std::size_t g = 0; g < ghost_owner.size(); ++g) part.rank_of[n_nodes + g] = part.rank_of[ghost_owner[g]];
      if (d.mean_fixed) part.rank_of[n_unknowns - 1] = procs.size - 1;
    }
    // Coefficients at a ghost are those of its boundary node.
    auto extend = [&](const std::vector<double>& v) {
      std::vector<double> out_v(v);
      for (int owner : ghost_owner) out_v.push_back(v[owner]);
      return out_v;
    };
    k_all = extend(d.k);
    f_all = extend(d.load);
  }

  // Every node's stencil in its own metric (the ghost, when it has one, second).
  void build_stencils() {
    Stopwatch clock;
    stencils.assign(n_nodes, {});
#pragma omp parallel for schedule(dynamic, 256)
    for (int i = first; i < last; ++i) stencils[i] = stencil_of(i, options.stencil(), builder->metric(i));
    s.times.add("stencils", clock.seconds());
  }

  // Every row's shape functions (choose_weights_at) and, at once, its rows (assemble_row),
  // in parallel over the nodes: a node's weights are released as soon as its rows hold them,
  // so that they never all stand in memory (6 x 12 doubles a node).
  void choose_weights_and_rows(System& sys) {
    Stopwatch clock;
    weights.assign(n_nodes, {});
    enlarged.assign(n_nodes, 0);
    repaired.assign(n_nodes, 0);
    full_rank.assign(n_nodes, 0);
    condition.assign(n_nodes, 0.0);
    condition_bounded.assign(n_nodes, 0);
    chosen_fit.assign(n_nodes, {0, 0.0});
    enriched.assign(n_nodes, 0);
    begin_rows(sys);
#pragma omp parallel for schedule(dynamic, 256)
    for (int i = first; i < last; ++i) {
      choose_weights_at(i);
      full_rank[i] = weights[i].full_rank;
      condition[i] = weights[i].condition;
      condition_bounded[i] = weights[i].condition_bounded;
      assemble_row(i, sys);
      weights[i] = ShapeWeights();
    }
    s.enriched_rows = static_cast<std::size_t>(std::count(enriched.begin(), enriched.end(), 1));
    s.times.add("shape_functions", clock.seconds());
  }

  // The stencils' statistics into the summary. False, with summary.message set, when some
  // stayed rank deficient, unless tolerate_failed (their rows are then left empty).
  bool check_stencils(bool tolerate_failed) {
    long long smallest = n_nodes > 0 ? 1 << 30 : 0, largest = 0, first_failed = n_nodes;
    double size_sum = 0.0;
    std::size_t failed = 0;
    for (int i = first; i < last; ++i) {
      const int size = static_cast<int>(stencils[i].size());
      smallest = std::min<long long>(smallest, size);
      largest = std::max<long long>(largest, size);
      size_sum += size;
      s.stencils_enlarged += enlarged[i];
      s.stencils_reweighted += repaired[i] == 1;
      s.stencils_nonpositive += repaired[i] == 2;
      if (!full_rank[i]) {
        if (failed == 0) first_failed = i;
        ++failed;
      }
    }
    s.max_condition = std::max(s.max_condition, exact_max_condition());
    // Over every process's rows (each process then reaches the same verdict).
    s.stencil_min = static_cast<int>(detail::min_across(smallest));
    s.stencil_max = static_cast<int>(-detail::min_across(-largest));
    std::vector<double> sums{size_sum, double(s.stencils_enlarged), double(s.stencils_reweighted), double(s.stencils_nonpositive),
                             double(failed)};
    detail::sum_across(sums);
    size_sum = sums[0];
    s.stencils_enlarged = static_cast<std::size_t>(sums[1]);
    s.stencils_reweighted = static_cast<std::size_t>(sums[2]);
    s.stencils_nonpositive = static_cast<std::size_t>(sums[3]);
    s.stencils_failed = static_cast<std::size_t>(sums[4]);
    s.max_condition = detail::max_across(s.max_condition);
    first_failed = detail::min_across(first_failed);
    s.stencil_mean = n_nodes > 0 ? size_sum / n_nodes : 0.0;
    if (s.stencils_failed > 0 && !tolerate_failed) {
      s.message = std::to_string(s.stencils_failed) + " stencils are rank deficient even after enlargement (the first" +
                  at(cloud, static_cast<std::size_t>(first_failed)) + ", " + to_string(cloud.kind[first_failed]) + ")";
      return false;
    }
    return true;
  }

  NodeData take_data() { return std::move(d); }

  // The buffers of the rows: one row per node and one per ghost.
  void begin_rows(System& sys) {
    sys.n_nodes = n_nodes;
    sys.n_unknowns = n_unknowns;
    sys.part = part;
    sys.fixed.assign(n_unknowns, 0);
    sys.failed.assign(n_unknowns, 0);
    sys.corner_value.assign(n_unknowns, 0);
    sys.scale = Eigen::VectorXd::Ones(n_unknowns);
    rows.assign(n_unknowns, {});
    rhs = Eigen::VectorXd(n_unknowns);
    stabilized.assign(n_nodes, 0);
    needs_missing_source.assign(n_nodes, 0);
    peclet.assign(n_nodes, 0.0);
  }

  // A row equilibrated (largest entry 1).
  void store(System& sys, int row, const std::vector<int>& st, std::vector<double>& coef, double b) {
    double scale = 0.0;
    for (double v : coef) scale = std::max(scale, std::abs(v));
    scale = scale > 0.0 ? 1.0 / scale : 1.0;
    rows[row].reserve(st.size());
    for (std::size_t j = 0; j < st.size(); ++j)
      if (coef[j] != 0.0) rows[row].emplace_back(st[j], coef[j] * scale);
    rhs(row) = b * scale;
    sys.scale(row) = scale;
  }

  // Node j's weight of the second derivative along v times |v|^2, v^T H v (H from the weights W).
  static double along(const Eigen::Matrix<double, kDerivatives, Eigen::Dynamic>& W, int j, const Vec2& v) {
    return v.x() * v.x() * W(kDxx, j) + 2.0 * v.x() * v.y() * W(kDxy, j) + v.y() * v.y() * W(kDyy, j);
  }

  // Adds -factor (b^T H b) u to row i, H from the quadratic fit (weight width 0.3) on twice the
  // row's stencil, b = a turned by 90 degrees: the smooth part that the crosswind term leaves
  // out. The wide stencil's nodes beyond the row's are appended to `stencil` and `coef`.
  // False (nothing added) when that fit is rank deficient.
  bool add_smooth_crosswind(int i, double factor, const Vec2& a, std::vector<int>& stencil, std::vector<double>& coef) const {
    const int size = std::min(60, 2 * static_cast<int>(stencils[i].size()));
    const std::vector<int> wide = builder->build(i, size, builder->metric(i));
    std::vector<Vec2> pts;
    pts.reserve(wide.size());
    for (int j : wide) pts.push_back(in_frame(i, j));
    const ShapeWeights w = wls_weights(pts, builder->metric(i), m, 0.3, options.max_condition);
    if (!w.full_rank) return false;
    const Vec2 across(-a.y(), a.x());
    for (std::size_t q = 0; q < wide.size(); ++q) {
      const double v = -factor * along(w.weights, static_cast<int>(q), across);
      const auto at = std::find(stencil.begin(), stencil.end(), wide[q]);
      if (at == stencil.end()) {
        stencil.push_back(wide[q]);
        coef.push_back(v);
      } else {
        coef[static_cast<std::size_t>(at - stencil.begin())] += v;
      }
    }
    return true;
  }

  // The rows of node i (its PDE or condition, and its ghost's flux condition) from its shape
  // functions. Thread-safe across nodes.
  void assemble_row(int i, System& sys) {
    {
      auto store = [&](int row, const std::vector<int>& st, std::vector<double>& coef, double b) { this->store(sys, row, st, coef, b); };
      if (!weights[i].full_rank) {
        // Only with tolerate_failed: the row (and its ghost's) stays empty.
        sys.failed[i] = 1;
        if (ghost_of[i] >= 0) sys.failed[ghost_of[i]] = 1;
        rhs(i) = 0.0;
        if (ghost_of[i] >= 0) rhs(ghost_of[i]) = 0.0;
        return;
      }
      const auto& st = stencils[i];
      const auto& W = weights[i].weights;
      const int n = static_cast<int>(st.size());
      std::vector<double> coef(n, 0.0);
      double b = 0.0;
      auto apply = [&](int derivative, const std::vector<double>& values) {
        double v = 0.0;
        for (int j = 0; j < n; ++j) v += W(derivative, j) * values[st[j]];
        return v;
      };
      const bool dirichlet = d.bc[i] == NodeBc::Dirichlet;
      if (at_flux_corner(i)) {
        // u_0 - sum_j w_j u_j = 0: the fit's value (docs/solver.md, "Corner singularities").
        for (int j = 0; j < n; ++j) coef[j] = -W(kValue, j);
        coef[0] += 1.0;
        store(i, st, coef, 0.0);
        sys.corner_value[i] = 1;
        return;
      }
      if (!dirichlet) {
        // The PDE, at interior nodes and at nodes with a flux condition.
        std::vector<int> widened;  // the row's stencil and the wide fit's nodes, when the crosswind term takes them
        const double kx = apply(kDx, k_all), ky = apply(kDy, k_all);
        const double bx = d.ax[i] - kx, by = d.ay[i] - ky;
        for (int j = 0; j < n; ++j) coef[j] = -d.k[i] * (W(kDxx, j) + W(kDyy, j)) + bx * W(kDx, j) + by * W(kDy, j);
        coef[0] += d.c[i];
        b = d.load[i];
        const double speed = std::hypot(d.ax[i], d.ay[i]);
        if (options.stabilization == Stabilization::Fic && speed > 0.0) {
          // FIC streamline term: tau a . grad(residual), with the convective part of the
          // residual; plus a crosswind diffusion of crosswind * tau |a|^2 across the flow, which
          // keeps unresolved layers free of overshoots (it is O(h^2) where the cloud resolves
          // the flow, since tau ~ h^2 / (12 k) there).
          const double crosswind = options.crosswind;
          const Vec2 a(d.ax[i], d.ay[i]);
          const double h = speed / builder->metric(i).length(a);  // spacing along the flow
          const double pe = speed * h / (2.0 * d.k[i]);
          const double tau = h * upwind_function(pe) / (2.0 * speed);
          peclet[i] = pe;
          stabilized[i] = pe > 0.01;
          // The crosswind part's tau from the spacing across the flow, at most the streamline
          // one's: on a cloud stretched along the flow (a layer parallel to it) the spacing along
          // the flow is the long one, and its tau would diffuse across the resolved layer.
          const Vec2 across(-a.y(), a.x());
          const double h_cross = speed / builder->metric(i).length(across);
          const double tau_cross = std::min(tau, h_cross * upwind_function(speed * h_cross / (2.0 * d.k[i])) / (2.0 * speed));
          for (int j = 0; j < n; ++j) coef[j] -= tau * along(W, j, a) + crosswind * tau_cross * along(W, j, across);
          b -= tau * (a.x() * apply(kDx, f_all) + a.y() * apply(kDy, f_all));
          if (!std::isfinite(b)) needs_missing_source[i] = 1;
          // The crosswind diffusion acts on the fluctuation of u: the crosswind second
          // derivative from this row's stencil less the one from a fit on twice as many nodes
          // (a local projection), so that it vanishes to O(h) where u is smooth and stays
          // where u varies on the scale of the stencil (an unresolved layer). Rows with a ghost
          // or a singular corner's functions keep the plain term.
          if (crosswind > 0.0 && ghost_of[i] < 0 && !enriched[i]) {
            widened = st;
            if (!add_smooth_crosswind(i, -crosswind * tau_cross, a, widened, coef)) widened.clear();
          }
        }
        store(i, widened.empty() ? st : widened, coef, b);
        if (d.mean_fixed) rows[i].emplace_back(n_unknowns - 1, sys.scale(i));
      }
      if (dirichlet) {
        sys.fixed[i] = 1;
        std::fill(coef.begin(), coef.end(), 0.0);
        coef[0] = 1.0;
        store(i, st, coef, d.g[i]);
      } else if (ghost_of[i] >= 0) {
        const Vec2 nrm = normal_of(i);
        for (int j = 0; j < n; ++j) coef[j] = d.k[i] * (nrm.x() * W(kDx, j) + nrm.y() * W(kDy, j));
        if (d.bc[i] == NodeBc::Robin) coef[0] += d.alpha[i];
        store(ghost_of[i], st, coef, d.g[i]);
      }
    }
  }

  // The rows after every node's: the mean's row of a closed surface, the checks, the matrix.
  void finish_rows(System& sys) {
    Stopwatch clock;
    if (d.mean_fixed && part.owns(n_unknowns - 1)) {
      // The mean's row: sum_i w_i u_i = target sum_i w_i, equilibrated.
      const int row = n_unknowns - 1;
      double w_max = 0.0, w_sum = 0.0;
      for (double w : d.mean_weight) {
        w_max = std::max(w_max, w);
        w_sum += w;
      }
      for (int i = 0; i < n_nodes; ++i) rows[row].emplace_back(i, d.mean_weight[i] / w_max);
      rhs(row) = d.mean_target * w_sum / w_max;
      sys.scale(row) = 1.0 / w_max;
    }
    long long missing = n_nodes;
    for (int i = first; i < last && missing == n_nodes; ++i)
      if (needs_missing_source[i]) missing = i;
    missing = detail::min_across(missing);
    if (missing < n_nodes)
      throw InputError(problem.source_where,
                       "the source is not finite at a Dirichlet node in the stencil of the PDE row" +
                           at(cloud, static_cast<std::size_t>(missing)) +
                           ", whose streamline stabilisation needs its gradient; give a source that is finite on the boundary");
    // Rows of nodes outside this process's block stay empty.
    for (int r = 0; r < n_unknowns; ++r)
      if (!part.owns(r)) rhs(r) = 0.0;
    for (int i = first; i < last; ++i) {
      s.stabilized_nodes += stabilized[i];
      s.max_peclet = std::max(s.max_peclet, peclet[i]);
    }
    s.stabilized_nodes = static_cast<std::size_t>(detail::sum_across(static_cast<long long>(s.stabilized_nodes)));
    s.max_peclet = detail::max_across(s.max_peclet);
    // The matrix straight from the rows (no row has a column twice): every column's entries
    // counted, reserved, then inserted row after row (so in order within each column), each
    // row released once it is in; no triplet list and no transposed copy stand beside them.
    Eigen::SparseMatrix<double>& A = sys.A;
    A.resize(n_unknowns, n_unknowns);
    Eigen::VectorXi per_column = Eigen::VectorXi::Zero(n_unknowns);
    for (const auto& row : rows)
      for (const auto& entry : row) ++per_column(entry.first);
    A.reserve(per_column);
    for (int r = 0; r < n_unknowns; ++r) {
      for (const auto& [j, v] : rows[r]) A.insert(r, j) = v;
      std::vector<std::pair<int, double>>().swap(rows[r]);
    }
    rows.clear();
    rows.shrink_to_fit();
    A.makeCompressed();
#ifdef __GLIBC__
    // The rows were many small blocks, freed now: give their pages back to the system before
    // the linear solver allocates its own (glibc keeps freed small blocks otherwise, and the
    // solver's large arrays come from elsewhere).
    malloc_trim(0);
#endif
    sys.rhs = std::move(rhs);
    s.nonzeros = static_cast<std::size_t>(detail::sum_across(static_cast<long long>(A.nonZeros())));
    s.ghost_nodes = ghost_pos.size();
    s.times.add("assembly", clock.seconds());
  }

 private:
  std::vector<int> stencil_of(int i, int size, const core::Metric2& metric) const {
    std::vector<int> st = builder->build(i, size, metric);
    if (ghost_of[i] >= 0) st.insert(st.begin() + 1, ghost_of[i]);
    return st;
  }
  // The outward normal of a boundary node in its frame: the normal in the parameters of a
  // flat domain, the conormal in the tangent plane of a surface.
  Vec2 normal_of(int i) const { return builder->on_surface() ? builder->conormal(i) : cloud.normal[i]; }
  // Node or ghost j in the frame of node i's stencil (the parameters on a flat domain, i's
  // tangent plane on a surface, which has no ghosts).
  Vec2 in_frame(int i, int j) const { return j < n_nodes ? builder->local(i, j) : ghost_pos[j - n_nodes]; }
  static double laplace_centre(const ShapeWeights& w) { return -(w.weights(kDxx, 0) + w.weights(kDyy, 0)); }

  // A PDE row needs a positive centre weight of -Laplace; where an irregular stencil gives a
  // non-positive one, the weight is widened (0.15, 0.3, 0.5 dm) and then the stencil enlarged.
  void choose_weights_at(int i) {
    if (at_flux_corner(i)) {
      // The value of the enriched fit over the corner's neighbours; the stencil enlarged
      // while that fit is rank deficient.
      int size = options.stencil();
      for (int attempt = 0; attempt < 4; ++attempt, size = (3 * size + 1) / 2) {
        stencils[i] = stencil_of(i, size, builder->metric(i));
        std::vector<Vec2> pts;
        for (int j : stencils[i]) pts.push_back(in_frame(i, j));
        if (detail::corner_value_weights(weights[i], pts, builder->metric(i), m, 0.3, *corner_of[i])) {
          enriched[i] = 1;
          return;
        }
        enlarged[i] = 1;
      }
      weights[i] = ShapeWeights();  // reported as rank deficient
      return;
    }
    if (d.bc[i] == NodeBc::Dirichlet) {
      // A Dirichlet row is u_i = g_i: no derivative weights are needed.
      weights[i].weights = Eigen::Matrix<double, kDerivatives, Eigen::Dynamic>::Zero(kDerivatives, 1);
      weights[i].weights(kValue, 0) = 1.0;
      weights[i].full_rank = true;
      weights[i].condition = 1.0;
      return;
    }
    ShapeWeights best;
    std::vector<int> best_stencil;
    std::pair<int, double> best_fit{0, 0.0};  // the chosen fit's frame and weight width
    double best_centre = -INFINITY, best_key = -INFINITY;
    bool best_enriched = false;
    const std::vector<const detail::SingularCorner*> near = corners_near(i);
    bool done = false;
    // Attempts: the node's metric at growing sizes; then, for a node whose metric does not
    // match its neighbourhood, the isotropic metric of its actual spacing (the distance to
    // its 6th nearest node).
    for (int frame = 0; frame < 2 && !done; ++frame) {
      const std::optional<core::Metric2> framed = frame_metric(i, frame);
      if (!framed) break;
      const core::Metric2 metric = *framed;
      int size = options.stencil();
      for (int attempt = 0; attempt < 4 && !done; ++attempt) {
        if (attempt > 0 || frame > 0) {
          if (attempt > 0) size = (3 * size + 1) / 2;
          stencils[i] = stencil_of(i, size, metric);
        }
        std::vector<Vec2> pts;
        pts.reserve(stencils[i].size());
        for (int j : stencils[i]) pts.push_back(in_frame(i, j));
        const std::vector<double> areas = area_weights_of(i);
        // Of the weight widths whose -Laplace centre is positive, the one with the smallest
        // bound of the Taylor remainder, sum_j |w_j| |xi_j|^p (the first term the basis does
        // not reproduce: p = the basis degree + 1).
        const Eigen::Matrix2d L = metric.sqrt().matrix();
        const int remainder_power = basis_degree(options.basis) + 1;
        // |xi_j|^p for each stencil node (the same for every width).
        std::vector<double> distance_power(pts.size());
        for (std::size_t j = 1; j < pts.size(); ++j) {
          const double r = (L * (pts[j] - pts[0])).norm();
          double v = r;
          for (int k = 1; k < remainder_power; ++k) v *= r;
          distance_power[j] = v;
        }
        double best_bound = INFINITY;
        bool positive = false;
        const std::vector<double> widths =
            options.weight_width > 0.0 ? std::vector<double>{options.weight_width} : std::vector<double>{0.15, 0.3, 0.5};
        for (double width : widths) {
          // Only whether the condition is below max_condition matters here; the exact value
          // is found afterwards where it can be the largest (exact_max_condition).
          ShapeWeights w = wls_weights(pts, metric, m, width, options.max_condition, areas);
          if (!w.full_rank || w.condition > options.max_condition) break;  // enlarge instead
          // Near a singular corner the candidate is the enriched fit. Its centre must be
          // positive and within a factor 2 of the polynomial fit's: where the singular
          // function is nearly a polynomial on the stencil, exactness for it can move the
          // weights far (measured: centre ratios from -7.6 to 6.4 at r >= 0.3 on an adapted cloud,
          // 0.76-1.19 next to the corner) and leave a weak row; a larger stencil then holds it.
          const double poly_centre = laplace_centre(w);
          const bool with_corners = !near.empty() && detail::enrich_weights(w, pts, metric, m, width, areas, near);
          const double centre = laplace_centre(w);
          const double ratio = with_corners && poly_centre > 0.0 ? centre / poly_centre : 1.0;
          if (centre > 0.0 && ratio >= 0.5 && ratio <= 2.0) {
            double bound = 0.0;
            for (std::size_t j = 1; j < pts.size(); ++j)
              bound += std::abs(w.weights(kDxx, static_cast<int>(j)) + w.weights(kDyy, static_cast<int>(j))) * distance_power[j];
            if (!positive || bound < best_bound) {
              best_bound = bound;
              best_centre = centre;
              best = std::move(w);
              best_stencil = stencils[i];
              best_fit = {frame, width};
              best_enriched = with_corners;
            }
            positive = true;
          } else if (const double key = centre > 0.0 ? std::min(ratio, 1.0 / ratio) : centre; !positive && key > best_key) {
            // None accepted yet: the largest centre, or a positive one nearest the polynomial's.
            best_key = key;
            best_centre = centre;
            best = std::move(w);
            best_stencil = stencils[i];
            best_fit = {frame, width};
            best_enriched = with_corners;
          }
        }
        if (positive) {
          if (best_centre > 0.0 && attempt + frame > 0) repaired[i] = 1;
          done = true;
        }
        if (attempt > 0 && !done) enlarged[i] = 1;
      }
    }
    if (!best_stencil.empty() && best_centre <= 0.0) repaired[i] = 2;
    if (best_stencil.empty()) {
      // Every attempt was rank deficient: keep the last, reported as failed below.
      std::vector<Vec2> pts;
      for (int j : stencils[i]) pts.push_back(in_frame(i, j));
      weights[i] = wls_weights(pts, builder->metric(i), m);
    } else {
      weights[i] = std::move(best);
      stencils[i] = std::move(best_stencil);
      chosen_fit[i] = best_fit;
      enriched[i] = best_enriched ? 1 : 0;
    }
  }

  // With SolverOptions::area_weights, on a row without convection: each stencil node's area
  // over the centre's, det(M_j)^(-1/2) / det(M_i)^(-1/2) (a ghost counts as the centre), the
  // factors of its weight in the fit; else none.
  std::vector<double> area_weights_of(int i) const {
    if (!options.area_weights || d.convects(static_cast<std::size_t>(i))) return {};
    const double centre = 1.0 / std::sqrt(builder->metric(i).det());
    std::vector<double> out;
    out.reserve(stencils[i].size());
    for (int j : stencils[i]) out.push_back(j < n_nodes ? 1.0 / std::sqrt(builder->metric(j).det()) / centre : 1.0);
    return out;
  }

  // The metric of a node's fits in attempt frame 0 (its own) or 1 (the isotropic metric of
  // its actual spacing, the distance to its 6th nearest node); none when that is zero.
  std::optional<core::Metric2> frame_metric(int i, int frame) const {
    if (frame == 0) return builder->metric(i);
    const std::vector<int> near = builder->build(i, 7, core::Metric2());
    double far = 0.0;
    for (int j : near) far = std::max(far, (in_frame(i, j) - in_frame(i, i)).norm());
    if (!(far > 0.0)) return std::nullopt;
    return core::Metric2::isotropic(far / std::sqrt(2.0));
  }

  // The largest exact condition over this process's full-rank rows. A row's fit may hold
  // only a bound of its condition (wls_fit's `enough`); the rows are taken by falling
  // bound, and a bounded one's exact value is computed again from its chosen fit until the
  // next bound is no larger than the largest exact value found: no row left can exceed it.
  double exact_max_condition() const {
    double largest = 0.0;
    std::vector<std::pair<double, int>> bounded;
    for (int i = first; i < last; ++i) {
      if (!full_rank[i]) continue;
      if (condition_bounded[i]) bounded.emplace_back(condition[i], i);
      else largest = std::max(largest, condition[i]);
    }
    std::sort(bounded.begin(), bounded.end(),
              [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    for (const auto& [bound, i] : bounded) {
      if (bound <= largest) break;
      std::vector<Vec2> pts;
      for (int j : stencils[i]) pts.push_back(in_frame(i, j));
      largest = std::max(largest,
                         wls_fit(pts, *frame_metric(i, chosen_fit[i].first), m, chosen_fit[i].second, 0.0, area_weights_of(i)).condition);
    }
    return largest;
  }

  const core::PointCloud& cloud;
  const Problem& problem;
  const SolverOptions& options;
  SolveSummary& s;
  const int n_nodes;
  const int m;  // basis size
  NodeData d;
  std::vector<int> ghost_of;  // the ghost's unknown of a node, or -1
  std::vector<Vec2> ghost_pos;
  std::vector<int> ghost_owner;
  int n_unknowns = 0;
  detail::Partition part;
  int first = 0, last = 0;           // the block of nodes whose rows this process assembles
  std::vector<double> k_all, f_all;  // k and f at nodes and ghosts
  std::optional<StencilBuilder> builder;
  std::vector<std::vector<int>> stencils;
  std::vector<ShapeWeights> weights;  // a node's, while its rows are assembled
  std::vector<char> enlarged, repaired, full_rank;
  std::vector<double> condition;
  std::vector<char> condition_bounded;                   // condition[i] is a bound only (ShapeWeights)
  std::vector<std::pair<int, double>> chosen_fit;        // per row: the chosen fit's frame and weight width
  std::vector<detail::SingularCorner> corners;           // whose functions the fits near them add
  std::vector<char> enriched;                            // rows whose fit has them
  std::vector<const detail::SingularCorner*> corner_of;  // per node: the singular corner whose flux node it is
  bool at_flux_corner(int i) const { return !corner_of.empty() && corner_of[i] != nullptr; }
  // The rows being assembled (begin_rows .. finish_rows).
  std::vector<std::vector<std::pair<int, double>>> rows;
  Eigen::VectorXd rhs;
  std::vector<char> stabilized;
  std::vector<char> needs_missing_source;  // rows whose streamline term needs the source at a Dirichlet node where it is not finite
  std::vector<double> peclet;
};

// Stencils, shape functions and assembly. Returns false, with summary.message set, when
// stencils stay rank deficient, unless tolerate_failed (their rows are then left empty and
// marked in System::failed). `sampled`: the problem at the nodes from the solve's assembly
// of the same cloud and problem, for the defect's (its rows take the defect's source), so
// that the expressions are evaluated once.
bool assemble(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options, SolveSummary& s, System& sys,
              bool tolerate_failed, const NodeData* sampled = nullptr) {
  const std::string invalid = options.validate();
  MFP_CHECK(invalid.empty(), "SolverOptions: " + invalid);
  s.nodes = cloud.size();
#ifdef _OPENMP
  s.threads = omp_get_max_threads();
#endif
  s.huge_pages = core::huge_pages_requested();
  Assembly a(cloud, problem, options, s);
  a.sample(sampled);
  a.add_ghosts();
  a.build_stencils();
  a.choose_weights_and_rows(sys);
  if (!a.check_stencils(tolerate_failed)) return false;
  a.finish_rows(sys);
  sys.data = a.take_data();
  return true;
}

// The weight of the second rows of least-squares collocation, and their stencils' size:
// docs/solver.md, "Least-squares collocation".
constexpr double kSecondRowWeight = 0.1;
int second_stencil_size(int n) { return std::min(60, (4 * n + 2) / 3); }

// Least-squares collocation: the second assembly (the same rules on stencils of 4/3 the
// size) and the overdetermined rows B over the free unknowns. One process, no mean row.
bool build_least_squares(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options, SolveSummary& s,
                         System& sys) {
  if (sys.part.size > 1) {
    s.message = "least-squares collocation runs in one process (mpirun -np 1, or collocation: square)";
    return false;
  }
  if (sys.data.mean_fixed) {
    s.message = "least-squares collocation does not fix a mean (a surface without Dirichlet or Robin conditions); use collocation: square";
    return false;
  }
  SolverOptions second = options;
  second.stencil_size = second_stencil_size(options.stencil());
  System sys2;
  SolveSummary s2;
  if (!assemble(cloud, problem, second, s2, sys2, true)) {
    s.message = s2.message;
    return false;
  }
  s.times.add("shape_functions", s2.times.total());
  System::LeastSquares ls;
  ls.weight = kSecondRowWeight;
  ls.second_scale = sys2.scale;
  ls.second_rhs = sys2.rhs;
  const int n = sys.n_unknowns;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> A = sys.A, A2 = sys2.A;
  std::vector<int> free_of(n, -1);
  ls.fixed_value = Eigen::VectorXd::Zero(n);
  for (int r = 0; r < n; ++r) {
    if (sys.fixed[r]) {
      ls.fixed_value(r) = sys.rhs(r) / A.coeff(r, r);
    } else {
      free_of[r] = static_cast<int>(ls.unknown_of.size());
      ls.unknown_of.push_back(r);
    }
  }
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> fixed_part;
  auto add = [&](const Eigen::SparseMatrix<double, Eigen::RowMajor>& M, int r, double w, bool from_second) {
    const int k = static_cast<int>(ls.origin.size());
    double f = 0.0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(M, r); it; ++it) {
      const int c = static_cast<int>(it.col());
      if (free_of[c] >= 0) t.emplace_back(k, free_of[c], w * it.value());
      else f += w * it.value() * ls.fixed_value(c);
    }
    ls.origin.emplace_back(from_second, r);
    fixed_part.push_back(f);
  };
  for (int r = 0; r < n; ++r)
    if (!sys.fixed[r]) add(A, r, 1.0, false);
  // The second assembly's PDE rows (its condition rows repeat the first's).
  for (int r = 0; r < sys.n_nodes; ++r)
    if (!sys2.fixed[r] && !sys2.failed[r] && sys.data.bc[r] != NodeBc::Dirichlet) add(A2, r, ls.weight, true);
  ls.B.resize(static_cast<Eigen::Index>(ls.origin.size()), static_cast<Eigen::Index>(ls.unknown_of.size()));
  ls.B.setFromTriplets(t.begin(), t.end());
  ls.fixed_part = Eigen::Map<Eigen::VectorXd>(fixed_part.data(), static_cast<Eigen::Index>(fixed_part.size()));
  sys.ls = std::move(ls);
  return true;
}

// The data c of the least-squares rows (B free = c), for rows' data given in the scaling of
// the first system's rows (datum(r) for its row r; the second assembly's rows take the same
// datum of their node in their own scaling), less the eliminated Dirichlet part when
// `with_fixed`.
Eigen::VectorXd least_squares_data(const System& sys, const Eigen::VectorXd& first_rows, const Eigen::VectorXd& second_rows,
                                   bool with_fixed) {
  const System::LeastSquares& ls = *sys.ls;
  Eigen::VectorXd c(ls.B.rows());
  for (Eigen::Index k = 0; k < c.size(); ++k) {
    const auto& [second, r] = ls.origin[static_cast<std::size_t>(k)];
    c(k) = second ? ls.weight * second_rows(r) : first_rows(r);
    if (with_fixed) c(k) -= ls.fixed_part(k);
  }
  return c;
}

// The least-squares solution of B free = c by the factorised normal equations; for the bases
// above the quadratic, one step of correction after it, free += N^-1 B^T (c - B free) (the corrected
// semi-normal equations). The normal equations square B's condition number, and their
// solution's forward error is what held a quartic solve's L-shape at 4e-10 to 2e-9 from its
// level 3 on; the step brings it to about that of a QR factorisation of B (docs/solver.md,
// "Least-squares collocation"). Taken for the bases above the quadratic: the quadratic
// basis's errors stay far above that level, and its suite measured no better with it.
bool solve_least_squares(const System& sys, detail::LinearSolver& linear, const Eigen::VectorXd& c, const SolverOptions& options,
                         Eigen::VectorXd& free, SolveSummary& s) {
  const System::LeastSquares& ls = *sys.ls;
  if (!linear.solve(ls.B.transpose() * c, free, s)) return false;
  if (basis_degree(options.basis) <= 2) return true;
  Eigen::VectorXd correction;
  SolveSummary sc;
  const Eigen::VectorXd g = ls.B.transpose() * (c - ls.B * free);
  if (!(g.cwiseAbs().maxCoeff() > 0.0)) return true;  // nothing left to correct
  if (!linear.solve(g, correction, sc)) {
    s.message = sc.message;
    return false;
  }
  free += correction;
  return true;
}

// Every unknown from the free ones (the Dirichlet values, or zeros for an error estimate).
Eigen::VectorXd all_unknowns(const System& sys, const Eigen::VectorXd& free, bool with_fixed) {
  const System::LeastSquares& ls = *sys.ls;
  Eigen::VectorXd x = with_fixed ? ls.fixed_value : Eigen::VectorXd::Zero(ls.fixed_value.size());
  for (std::size_t k = 0; k < ls.unknown_of.size(); ++k) x(ls.unknown_of[k]) = free(static_cast<Eigen::Index>(k));
  return x;
}

// Whether the system is solved by least-squares collocation: as asked, or with `auto` where
// some PDE row has convection and the system is factorised directly in one process without
// a mean row (what least squares supports; docs/solver.md, "Least-squares collocation").
bool least_squares_chosen(const SolverOptions& options, const System& sys) {
  if (options.collocation != Collocation::Auto) return options.collocation == Collocation::LeastSquares;
  if (sys.part.size > 1 || sys.data.mean_fixed ||
      detail::linear_solver_kind(options, static_cast<std::size_t>(sys.n_unknowns), false) != LinearSolverKind::Direct)
    return false;
  if (options.least_squares_preferred) return true;
  for (int r = 0; r < sys.n_nodes; ++r)
    if (!sys.fixed[r] && sys.data.convects(static_cast<std::size_t>(r))) return true;
  return false;
}

// The collocated rows' residual at the exact solution, per node (Solution::truncation);
// each process has its own rows, every process gets all of them.
std::vector<double> row_truncation(const core::PointCloud& cloud, const Problem& problem, const System& sys) {
  if (!problem.exact || sys.data.mean_fixed) return {};
  const auto n = static_cast<Eigen::Index>(sys.n_nodes);
  // Ghost unknowns (flux conditions) have no exact value: the rows that read one get nan.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(sys.n_unknowns);
  std::vector<char> reads_ghost(static_cast<std::size_t>(n), 0);
  for (Eigen::Index col = n; col < sys.A.cols(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(sys.A, col); it; ++it)
      if (it.row() < n && it.value() != 0.0) reads_ghost[static_cast<std::size_t>(it.row())] = 1;
  try {
    core::parallel_for(0, static_cast<std::size_t>(n), problem.thread_safe,
                       [&](std::size_t i) { u(static_cast<Eigen::Index>(i)) = problem.exact(cloud.uv[i]); });
  } catch (const std::exception&) {
    return {};  // not evaluable at every node (every process evaluates all of them alike)
  }
  const Eigen::VectorXd residual = (sys.A * u - sys.rhs).head(n);
  // NaN where the owner collocates no PDE: it survives the sum of the others' zeros.
  std::vector<double> out(static_cast<std::size_t>(n), 0.0);
  for (int r = 0; r < sys.n_nodes; ++r) {
    if (!sys.part.owns(r)) continue;
    out[static_cast<std::size_t>(r)] = sys.fixed[r] || sys.failed[r] || sys.corner_value[r] || reads_ghost[static_cast<std::size_t>(r)]
                                           ? std::numeric_limits<double>::quiet_NaN()
                                           : residual(r) / sys.scale(r);
  }
  detail::sum_across(out);
  return out;
}

// Assembles, factorises and solves; x holds every unknown (nodes, then ghosts). Without
// keep_data the problem at the nodes (System::data, for a second assembly) is released
// before the linear solver is set up.
bool solve_system(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options, SolveSummary& s, System& sys,
                  std::unique_ptr<detail::LinearSolver>& linear, Eigen::VectorXd& x, bool keep_data, std::vector<double>& truncation) {
  s.ranks = processes().size;
  if (!assemble(cloud, problem, options, s, sys, false)) return false;
  truncation = row_truncation(cloud, problem, sys);  // before PETSc's set-up releases A
  if (least_squares_chosen(options, sys)) {
    if (!build_least_squares(cloud, problem, options, s, sys)) return false;
    Eigen::SparseMatrix<double>& normal = sys.ls->normal;
    normal = sys.ls->B.transpose() * sys.ls->B;
    linear = detail::make_normal_equations_solver(options, static_cast<std::size_t>(normal.rows()));
    if (!linear->factorize(normal, sys.part, options, s)) return false;
    Eigen::VectorXd free;
    if (!solve_least_squares(sys, *linear, least_squares_data(sys, sys.rhs, sys.ls->second_rhs, true), options, free, s)) return false;
    x = all_unknowns(sys, free, true);
    s.collocation_rows = static_cast<std::size_t>(sys.ls->B.rows());
    return true;
  }
  const bool bordered = sys.data.mean_fixed;
  if (!keep_data) sys.data = NodeData();
  linear = detail::make_linear_solver(options, static_cast<std::size_t>(sys.n_unknowns), sys.part.size, bordered);
  if (!linear->factorize(sys.A, sys.part, options, s)) return false;  // PETSc's releases sys.A
  return linear->solve(sys.rhs, x, s);
}

std::vector<double> node_values(const Eigen::VectorXd& x, std::size_t n) {
  std::vector<double> out(n, 0.0);
  if (static_cast<std::size_t>(x.size()) >= n)
    for (std::size_t i = 0; i < n; ++i) out[i] = x(static_cast<Eigen::Index>(i));
  return out;
}

}  // namespace

Solution solve(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options) {
  Solution out;
  System sys;
  std::unique_ptr<detail::LinearSolver> linear;
  Eigen::VectorXd x;
  out.summary.converged = solve_system(cloud, problem, options, out.summary, sys, linear, x, false, out.truncation);
  out.u = node_values(x, cloud.size());
  return out;
}

EstimatedSolution solve_and_estimate(const core::PointCloud& cloud, const Problem& problem, const SolverOptions& options,
                                     const SolverOptions& higher) {
  EstimatedSolution out;
  System sys;
  std::unique_ptr<detail::LinearSolver> linear;
  Eigen::VectorXd x;
  SolveSummary& s = out.solution.summary;
  s.converged = solve_system(cloud, problem, options, s, sys, linear, x, true, out.solution.truncation);
  out.solution.u = node_values(x, cloud.size());
  if (!s.converged) return out;
  // Defect correction: the higher-order operator L3 applied to uh gives the defect
  // d = f - L3 uh, which approximates the truncation error of the scheme at uh; the error
  // e = u - uh then solves A e = d (in the rows' scaling of A).
  Stopwatch clock;
  SolverOptions h = higher;
  h.stabilization = Stabilization::None;  // the PDE itself: the stabilisation's own error counts
  System sys3;
  SolveSummary s3;
  if (!assemble(cloud, problem, h, s3, sys3, true, &sys.data)) {
    out.message = s3.message;
    return out;
  }
  MFP_CHECK(sys3.n_unknowns == sys.n_unknowns, "the higher-order system has other unknowns");
  const Eigen::VectorXd defect = sys3.rhs - sys3.A * x;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(sys.n_unknowns);
  // Each process has the defect of its own rows; every process gets all of them (NaN where
  // the PDE is not collocated: the owner's NaN survives the sum of the others' zeros).
  out.defect.assign(cloud.size(), 0.0);
  for (int r = 0; r < sys.n_unknowns; ++r) {
    if (!sys.part.owns(r)) continue;
    if (sys.fixed[r] || sys3.failed[r]) {
      if (r < sys.n_nodes) out.defect[r] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    b(r) = defect(r) / sys3.scale(r) * sys.scale(r);
    // A flux corner's value row has no PDE defect (for the metric it takes its neighbours').
    if (r < sys.n_nodes) out.defect[r] = sys.corner_value[r] ? std::numeric_limits<double>::quiet_NaN() : defect(r) / sys3.scale(r);
  }
  detail::sum_across(out.defect);
  out.rows_skipped =
      static_cast<std::size_t>(detail::sum_across(static_cast<long long>(std::count(sys3.failed.begin(), sys3.failed.end(), 1))));
  Eigen::VectorXd e;
  SolveSummary se;
  if (sys.ls) {
    // Least squares: the same normal equations, each node's defect as the datum of both its
    // rows (in their own scalings; zero on the Dirichlet values).
    Eigen::VectorXd second = Eigen::VectorXd::Zero(sys.n_nodes);
    for (int r = 0; r < sys.n_nodes; ++r)
      if (std::isfinite(out.defect[r])) second(r) = out.defect[r] * sys.ls->second_scale(r);
    Eigen::VectorXd free;
    if (!solve_least_squares(sys, *linear, least_squares_data(sys, b, second, false), options, free, se)) {
      out.message = "the defect-correction solve failed: " + se.message;
      return out;
    }
    e = all_unknowns(sys, free, false);
  } else if (!linear->solve(b, e, se)) {
    out.message = "the defect-correction solve failed: " + se.message;
    return out;
  }
  out.error = node_values(e, cloud.size());
  out.estimated = true;
  out.seconds = clock.seconds();
  return out;
}

}  // namespace mfp::solver
