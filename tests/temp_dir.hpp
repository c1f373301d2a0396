// Temporary folders for the tests: one per name and process, removed when the process ends
// unless one of its tests failed (then they are kept and named on stderr, to look into) or
// MFP_KEEP_TEST_DIRS is set.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace mfp::test {

class TempDirs {
 public:
  static TempDirs& instance() {
    static TempDirs dirs;
    return dirs;
  }
  void add(const std::filesystem::path& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }
  TempDirs(const TempDirs&) = delete;
  TempDirs& operator=(const TempDirs&) = delete;
  ~TempDirs() {
    if (::getpid() != owner_) return;  // a forked child leaves its parent's folders alone
    const bool keep = ::testing::UnitTest::GetInstance()->failed_test_count() > 0 || std::getenv("MFP_KEEP_TEST_DIRS") != nullptr;
    for (const auto& dir : dirs_) {
      if (keep) {
        std::fprintf(stderr, "kept %s\n", dir.c_str());
      } else {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
      }
    }
  }

 private:
  TempDirs() = default;
  pid_t owner_ = ::getpid();
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
};

// A fresh temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mfp-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  TempDirs::instance().add(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace mfp::test
