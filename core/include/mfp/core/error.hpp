// Errors. Bad input (case file, geometry, metric, expression) is an InputError that carries
// where it came from (file:line:column and the key); the CLI prints it as one line and exits
// with code 2. Broken invariants are programming errors checked by MFP_CHECK, always on.
#pragma once

#include <stdexcept>
#include <string>

namespace mfp::core {

// Where a value came from in an input file. line and column are 1-based; 0 means unknown.
struct SourceRef {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  // dotted path, e.g. "geometry.curves[2].radius"

  // "file:line:column: key" (parts that are unknown are left out).
  std::string prefix() const;
  SourceRef child(const std::string& sub_key) const;
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceRef where, const std::string& message);
  const SourceRef& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceRef where_;
  std::string message_;
};

// s with its control characters (below 0x20, and 0x7f) written as \xNN, so that a message
// quoting an id or a key from the input stays one printable line.
std::string printable(const std::string& s);

// A broken invariant: a bug in mfp, not in the input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Where the check stands comes from the macro (__FILE__, __LINE__, __func__): plain and
// portable (clang 14 with libstdc++ 12 has no std::source_location).
[[noreturn]] void fail_check(const char* condition, const std::string& message, const char* file, int line, const char* function);

}  // namespace mfp::core

#define MFP_CHECK(cond, msg)                                                          \
  do {                                                                                \
    if (!(cond)) ::mfp::core::fail_check(#cond, (msg), __FILE__, __LINE__, __func__); \
  } while (false)
