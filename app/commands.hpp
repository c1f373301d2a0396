// The commands of the mfp command line (main.cpp parses, these run). Each throws
// core::InputError for bad input (main prints it on one line and exits 2) and returns the
// exit code otherwise: 0 success, 3 a numerical failure.
#pragma once

#include "mfp/generator/generator.hpp"
#include "mfp/io/case.hpp"
#include "mfp/io/generate.hpp"

#include <string>
#include <vector>

namespace mfp::app {

// One generated case, written to its folder: what `generate` prints and `bench` tabulates.
struct Generated {
  std::string brief;  // the generator's one-line report
  std::size_t points = 0, patches = 1;
  generator::QualityStats quality;
  double seconds = 0.0;
};
Generated generate_and_write(const io::Case& c, const std::string& dir);

// The case files named on the command line: files as given, folders by their *.yaml
// entries in name order.
std::vector<std::string> case_files(const std::vector<std::string>& paths);

// What the command is doing now ("generating the cloud", "solving", "adaptive level 3:
// estimate"), for the one line that reports running out of memory (main.cpp).
std::string& activity();

// Refuses (core::InputError at solver.linear_solver) a choice that cannot run across this
// run's processes: Eigen's iterative solver under mpirun -np K > 1.
void check_processes(const io::Case& c);

int run_check(const std::string& path);
int run_generate(const std::string& path, const std::string& out_dir);
int run_solve(const std::string& path, const std::string& out_dir);

struct AdaptFlags {
  bool resume = false;    // --resume: continue after the last complete level
  bool baseline = false;  // --baseline: also run the uniform baseline (as adapt.baseline: true)
  bool progress = true;   // a progress line on stderr when it is a terminal
  bool timings = true;    // false (--no-timings): no wall-clock times in the files, which are then reproducible bit for bit
};
int run_adapt(const std::string& path, const std::string& out_dir, const AdaptFlags& flags);
int run_compare(const std::vector<std::string>& dirs, const std::string& plot_path);
// peer_dir: a peer's results (PEER/<case>/convergence.csv), or "" for none.
int run_bench(const std::vector<std::string>& paths, const std::string& out_dir, const std::string& peer_dir = "");

}  // namespace mfp::app
