// The source at the nodes (docs/solver.md, "The source at the nodes"): what the PDE rows
// collocate and what the estimate's defect compares with.
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/solver/options.hpp"
#include "mfp/solver/problem.hpp"
#include "mfp/solver/stencil.hpp"

#include <cstddef>
#include <vector>

namespace mfp::solver::detail {

struct NodeSources {
  // What row i collocates: with SourceRule::Point (the default) the point value f(x_i) where
  // f is resolved at the node's scale, and where it is not the mean of f over node i's metric
  // disc of radius one spacing, weighted by the hat 1 - r (the load of a linear finite element
  // divided by the hat's integral); with SourceRule::Mean that mean at every interior node.
  std::vector<double> load;
  // For the defect f - L3 uh: f(x_i) where f is resolved at the node's scale, the mean where
  // it is not (a point value next to a singularity is no value of the equation's data).
  std::vector<double> defect;
  std::size_t unresolved = 0;  // interior nodes where f is not resolved at their scale
};

// point: f at every node (NaN where not finite at a Dirichlet node). Only interior nodes take
// means (boundary rows and Dirichlet nodes keep their point values); the discs stay inside
// the domain (their radius is at most 0.95 x the metric distance to the boundary).
// Evaluates f node by node, in parallel when `parallel` (f may then be called from several
// threads at once: Problem::thread_safe); the same values either way.
NodeSources node_sources(const core::PointCloud& cloud, const StencilBuilder& stencils, const ScalarFunction& f,
                         const std::vector<double>& point, SourceRule rule, bool parallel = false);

}  // namespace mfp::solver::detail
