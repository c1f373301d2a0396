// mfp as a library: every public header. Link mfp::mfp (or the modules you use:
// mfp::core, mfp::generator, mfp::solver, mfp::adapt, mfp::io) after find_package(mfp);
// examples/ has small programs on this API, docs/library.md the overview.
#pragma once

#include "mfp/version.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/metric.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/core/types.hpp"

#include "mfp/generator/connectivity.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/generator/geometry/geometry.hpp"
#include "mfp/generator/surface_model.hpp"

#include "mfp/solver/options.hpp"
#include "mfp/solver/problem.hpp"
#include "mfp/solver/processes.hpp"
#include "mfp/solver/solver.hpp"

#include "mfp/adapt/estimate.hpp"
#include "mfp/adapt/loop.hpp"
#include "mfp/adapt/next_metrics.hpp"
#include "mfp/adapt/options.hpp"

#include "mfp/io/case.hpp"
#include "mfp/io/generate.hpp"
#include "mfp/io/run_folder.hpp"
#include "mfp/io/writers.hpp"
