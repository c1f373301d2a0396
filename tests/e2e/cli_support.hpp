// Helpers of the command-line tests: running the mfp binary and reading what it wrote.
#pragma once

#include "support.hpp"

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mfp::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int code = -1;
  std::string out, err;
};

// `launcher`: a command that starts mfp (mpirun -np 2), or "" to run it directly.
inline CliRun run_mfp(const std::string& args, const std::filesystem::path& dir, const std::string& launcher = "") {
  const std::string out_file = (dir / "stdout.txt").string(), err_file = (dir / "stderr.txt").string();
  const std::string cmd = (launcher.empty() ? "" : launcher + " ") + MFP_BINARY + " " + args + " >" + out_file + " 2>" + err_file;
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

inline std::string small_lshape(int levels) {
  std::string text = slurp(test::source_path("cases/benchmarks/lshape.yaml"));
  text.replace(text.find("levels: 8"), 9, "levels: " + std::to_string(levels));
  return text;
}

inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& path, std::string* header = nullptr) {
  std::ifstream csv(path);
  std::string line;
  std::getline(csv, line);
  if (header) *header = line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::vector<std::string> f;
    for (std::string v; std::getline(row, v, ',');) f.push_back(v);
    rows.push_back(std::move(f));
  }
  return rows;
}

}  // namespace mfp::test
