// Strict reading of YAML nodes with file:line:column errors (yaml-cpp marks).
#pragma once

#include "mfp/core/error.hpp"
#include "mfp/core/types.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace mfp::io::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  core::SourceRef ref(const YAML::Node& node, const std::string& key) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const;

  // Errors for every key of the map not in `allowed`, and when the node is not a map.
  void expect_map(const YAML::Node& node, const std::string& key, std::initializer_list<const char*> allowed) const;
  void expect_sequence(const YAML::Node& node, const std::string& key) const;
  // Required child (error naming parent.key when missing).
  YAML::Node require(const YAML::Node& map, const std::string& parent, const std::string& child) const;

  double number(const YAML::Node& node, const std::string& key) const;
  long long integer(const YAML::Node& node, const std::string& key) const;
  // A whole number that fits an int (|v| <= 1e9); the range checks of the key come after.
  int small_integer(const YAML::Node& node, const std::string& key) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  std::string string(const YAML::Node& node, const std::string& key) const;
  // The position of the node's string among `names`; else an error "unknown <what> 'v'; one
  // of a, b, c" (what: the key's last part).
  int choice(const YAML::Node& node, const std::string& key, const std::vector<std::string>& names) const;
  // A scalar as expression text (numbers stay as written).
  std::string expression_text(const YAML::Node& node, const std::string& key) const;
  core::Vec2 vec2(const YAML::Node& node, const std::string& key) const;
  std::vector<core::Vec2> vec2_list(const YAML::Node& node, const std::string& key) const;
  std::vector<double> number_list(const YAML::Node& node, const std::string& key) const;

  static std::string join(const std::string& parent, const std::string& child) { return parent.empty() ? child : parent + "." + child; }
  static std::string index(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }

 private:
  std::string file_;
};

}  // namespace mfp::io::detail
