// mfp: the command line. Sample runs:
//   mfp check cases/generator/plate-with-holes.yaml
//   mfp generate cases/generator/plate-with-holes.yaml -o out/plate
//   mfp solve cases/solver/poisson-square.yaml
//   mfp adapt cases/benchmarks/lshape.yaml --baseline
// Exit codes: 0 success, 2 bad input (one line on stderr naming file:line:column and the
// key), 3 a numerical failure (reported; completed adaptive levels are kept), 1 an
// internal error.
#include "commands.hpp"

#include "mfp/core/allocator.hpp"
#include "mfp/core/error.hpp"
#include "mfp/io/writers.hpp"
#include "mfp/solver/processes.hpp"
#include "mfp/version.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <omp.h>

#include <cstdio>
#include <new>
#include <string>
#include <vector>

using mfp::core::InputError;

namespace {
// The commands that build clouds (the others start once: no cloud, no huge pages needed).
bool builds_clouds(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "generate" || a == "solve" || a == "adapt" || a == "bench") return true;
  }
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  if (builds_clouds(argc, argv)) mfp::core::restart_with_huge_pages(argv);
  mfp::core::tune_allocator_for_large_clouds();
  // Under mpirun every process runs the same command on the same, replicated cloud; only
  // rank 0 prints results and writes files (docs/solver.md, "Runs across processes").
  mfp::solver::start_processes();
  const int rank = mfp::solver::processes().rank;
  auto logger = spdlog::stderr_color_mt("mfp");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(spdlog::level::warn);

  CLI::App app{"mfp: metric finite points (adaptive meshless computation)"};
  app.set_version_flag("--version", std::string("mfp ") + mfp::version());
  app.require_subcommand(1);
  app.fallthrough();  // global options (-v, -j) may follow the subcommand
  bool verbose = false, quiet = false;
  CLI::Option* verbose_flag = app.add_flag("-v,--verbose", verbose, "log progress to stderr");
  app.add_flag("-q,--quiet", quiet, "print nothing but errors (no result lines on stdout, no progress line)")->excludes(verbose_flag);
  std::string case_path, out_dir;

  CLI::App* gen = app.add_subcommand("generate", "generate the point cloud of a case");
  gen->add_option("case", case_path, "case file (YAML)")->required();
  gen->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  CLI::App* solve = app.add_subcommand("solve", "generate the cloud of a case and solve its problem");
  solve->add_option("case", case_path, "case file (YAML)")->required();
  solve->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  int threads = 0;
  app.add_option("-j,--threads", threads, "threads for parallel phases (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  CLI::App* adapt = app.add_subcommand("adapt", "run the adaptive loop: generate, solve, estimate, fit, regenerate");
  adapt->add_option("case", case_path, "case file (YAML)")->required();
  adapt->add_option("-o,--output", out_dir, "output folder (overrides output.dir)");
  mfp::app::AdaptFlags adapt_flags;
  adapt->add_flag("--resume", adapt_flags.resume, "continue after the last complete level in the output folder");
  adapt->add_flag("--baseline", adapt_flags.baseline, "also run the uniform baseline (into the output folder's uniform/)");
  bool no_progress = false;
  adapt->add_flag("--no-progress", no_progress, "no progress line on stderr");
  bool no_timings = false;
  adapt->add_flag(
      "--no-timings", no_timings,
      "leave the wall-clock times out of the files (t_* empty in convergence.csv), which are then the same bit for bit on every run");
  std::vector<std::string> compare_dirs;
  CLI::App* compare = app.add_subcommand("compare", "convergence tables of mfp adapt runs side by side, with fitted rates");
  compare->add_option("dirs", compare_dirs, "output folders of mfp adapt")->required();
  std::string plot_path = "compare.svg";
  compare->add_option("-o,--output,--plot", plot_path,
                      "folder for the log-log plot of the runs, FOLDER/compare.svg (a name ending in .svg: the plot file; "
                      "default compare.svg here, '' for none)");
  std::vector<std::string> bench_paths;
  CLI::App* bench = app.add_subcommand(
      "bench", "run every case of the given folders or files: Table 2 for generator cases, adaptive against uniform for adaptive ones");
  bench->add_option("cases", bench_paths, "case files or folders of case files")->required();
  bench->add_option("-o,--output", out_dir, "output folder (default out/bench); each case goes to a subfolder");
  std::string peer_dir;
  bench->add_option("--peer", peer_dir,
                    "a peer's results, PEER/<case>/convergence.csv (bench/peers/freefem.sh writes them): its error at mfp's final points");
  CLI::App* check = app.add_subcommand("check", "validate a case and estimate its point count");
  check->add_option("case", case_path, "case file (YAML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mfp: %s (see mfp --help)\n", e.what());
    return 2;
  }
  if (verbose) spdlog::set_level(spdlog::level::info);
  if (rank > 0) {
    mfp::io::set_process_writes(false);
    quiet = true;
    spdlog::set_level(spdlog::level::err);
  }
  if (quiet) {
    // Every result line goes to stdout; errors and warnings go to stderr and stay.
    if (std::freopen("/dev/null", "w", stdout) == nullptr) {
      std::fprintf(stderr, "mfp: -q: cannot silence stdout\n");
      return 1;
    }
    no_progress = true;
  }

  try {
    if (threads > 0) omp_set_num_threads(threads);
    adapt_flags.progress = !no_progress;
    adapt_flags.timings = !no_timings;
    if (*gen) return mfp::app::run_generate(case_path, out_dir);
    if (*solve) return mfp::app::run_solve(case_path, out_dir);
    if (*adapt) return mfp::app::run_adapt(case_path, out_dir, adapt_flags);
    if (*compare) return mfp::app::run_compare(compare_dirs, plot_path);
    if (*check) return mfp::app::run_check(case_path);
    if (*bench) return mfp::app::run_bench(bench_paths, out_dir, peer_dir);
  } catch (const InputError& e) {
    if (rank == 0) std::fprintf(stderr, "mfp: %s\n", e.what());  // every process refuses the same input
    return 2;
  } catch (const std::bad_alloc&) {
    // The case asked for more than the machine has: one line naming what was being built.
    std::fprintf(stderr,
                 "mfp: %s: out of memory while %s; ask for fewer points (a coarser metric, generator.max_points, adapt.max_points; "
                 "mfp check estimates the count)\n",
                 mfp::core::printable(case_path).c_str(), mfp::app::activity().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mfp: internal error: %s\n", mfp::core::printable(e.what()).c_str());
    return 1;
  }
  return 0;
}
