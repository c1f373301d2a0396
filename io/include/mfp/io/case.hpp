// Case files (YAML): read_case() turns a file into a validated Case, or throws a
// core::InputError naming file:line:column and the key. The format is documented in
// docs/case-files.md.
#pragma once

#include "mfp/core/error.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/generator/generator.hpp"
#include "mfp/generator/geometry/geometry.hpp"

#include <map>
#include <memory>
#include <string>

namespace mfp::io {

struct MetricSpec {
  enum class Form { Isotropic, Spacing, Tensor, Background };
  Form form = Form::Isotropic;
  std::shared_ptr<const core::MetricField> field;
  core::SourceRef where;
};

struct Case {
  std::string file;  // as given on the command line
  std::string name;
  generator::Geometry geometry;
  MetricSpec metric;
  generator::GeneratorOptions generator;
  std::string output_dir;
  // Where each key that was read stands in the file.
  std::map<std::string, core::SourceRef> keys;

  // The location of a key (or of its nearest given parent, or the file itself).
  core::SourceRef ref(const std::string& key) const;
  // An InputError without a file (raised by a library module) gets this case's location.
  core::InputError locate(const core::InputError& e) const;
};

Case read_case(const std::string& path);

}  // namespace mfp::io
