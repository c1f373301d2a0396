#include "yaml_util.hpp"

#include <algorithm>

#include <cmath>
#include <map>
#include <sstream>

namespace mfp::io::detail {

core::SourceRef YamlReader::ref(const YAML::Node& node, const std::string& key) const {
  core::SourceRef r;
  r.file = file_;
  r.key = key;
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      r.line = m.line + 1;
      r.column = m.column + 1;
    }
  }
  return r;
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
  throw core::InputError(ref(node, key), message);
}

namespace {
const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "an undefined value";
  }
}
}  // namespace

void YamlReader::expect_map(const YAML::Node& node, const std::string& key, std::initializer_list<const char*> allowed) const {
  if (!node.IsMap()) fail(node, key, std::string("expected a map, got ") + type_name(node));
  // yaml-cpp keeps duplicate keys and node[k] answers with the first: refuse them instead.
  std::map<std::string, int> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail(kv.first, key, std::string("expected a key name, got ") + type_name(kv.first));
    const std::string k = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    if (const auto [it, fresh] = seen.emplace(k, line); !fresh)
      fail(kv.first, join(key, k), "duplicate key '" + k + "' (first given on line " + std::to_string(it->second) + ")");
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) {
      std::ostringstream msg;
      msg << "unknown key '" << k << "'; allowed:";
      for (const char* a : allowed) msg << ' ' << a;
      fail(kv.first, join(key, k), msg.str());
    }
  }
}

void YamlReader::expect_sequence(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence()) fail(node, key, std::string("expected a list, got ") + type_name(node));
}

YAML::Node YamlReader::require(const YAML::Node& map, const std::string& parent, const std::string& child) const {
  const YAML::Node n = map[child];
  if (!n.IsDefined() || n.IsNull()) fail(map, join(parent, child), "required key '" + child + "' is missing");
  return n;
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, std::string("expected a number, got ") + type_name(node));
  const std::string s = node.Scalar();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || s.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(v))
    fail(node, key, "expected a finite number, got '" + s + "'");
  return v;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& key) const {
  const double v = number(node, key);
  if (v != std::floor(v) || std::abs(v) > 9.0e15) fail(node, key, "expected a whole number, got '" + node.Scalar() + "'");
  return static_cast<long long>(v);
}

int YamlReader::small_integer(const YAML::Node& node, const std::string& key) const {
  const long long v = integer(node, key);
  if (v < -1'000'000'000LL || v > 1'000'000'000LL)
    fail(node, key, "expected a whole number of at most 1e9 in size, got '" + node.Scalar() + "'");
  return static_cast<int>(v);
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  if (node.IsScalar()) {
    const std::string s = node.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  fail(node, key, "expected true or false, got " + (node.IsScalar() ? "'" + node.Scalar() + "'" : std::string(type_name(node))));
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, std::string("expected a string, got ") + type_name(node));
  return node.Scalar();
}

int YamlReader::choice(const YAML::Node& node, const std::string& key, const std::vector<std::string>& names) const {
  const std::string v = string(node, key);
  const auto it = std::find(names.begin(), names.end(), v);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  std::string all;
  for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
  fail(node, key, "unknown " + key.substr(key.rfind('.') + 1) + " '" + v + "'; one of " + all);
}

std::string YamlReader::expression_text(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, std::string("expected a number or an expression, got ") + type_name(node));
  return node.Scalar();
}

core::Vec2 YamlReader::vec2(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 2) fail(node, key, "expected a point [x, y]");
  return {number(node[0], key + "[0]"), number(node[1], key + "[1]")};
}

std::vector<core::Vec2> YamlReader::vec2_list(const YAML::Node& node, const std::string& key) const {
  expect_sequence(node, key);
  std::vector<core::Vec2> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(vec2(node[i], index(key, i)));
  return out;
}

std::vector<double> YamlReader::number_list(const YAML::Node& node, const std::string& key) const {
  expect_sequence(node, key);
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(number(node[i], index(key, i)));
  return out;
}

}  // namespace mfp::io::detail
