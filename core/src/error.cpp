#include "mfp/core/error.hpp"

#include <sstream>

namespace mfp::core {

std::string SourceRef::prefix() const {
  std::ostringstream out;
  if (!file.empty()) {
    out << file;
    if (line > 0) out << ':' << line << ':' << column;
    out << ": ";
  }
  if (!key.empty()) out << key << ": ";
  return out.str();
}

SourceRef SourceRef::child(const std::string& sub_key) const {
  SourceRef r = *this;
  if (r.key.empty() || sub_key.empty() || sub_key.front() == '[') r.key += sub_key;
  else r.key += "." + sub_key;
  return r;
}

std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

InputError::InputError(SourceRef where, const std::string& message)
    : std::runtime_error(printable(where.prefix() + message)), where_(std::move(where)), message_(message) {}

void fail_check(const char* condition, const std::string& message, const char* file, int line, const char* function) {
  std::ostringstream out;
  out << "internal error at " << file << ':' << line << " (" << function << "): check '" << condition << "' failed: " << message;
  throw InternalError(out.str());
}

}  // namespace mfp::core
