// Expressions of the case files (muparser syntax) in the variables x, y (and z where a
// caller allows it), with the constant pi. Compilation errors (syntax, unknown variables)
// and non-finite values are InputErrors naming the key and, for values, the point.
// An Expression may be evaluated from several threads at once (a parser per thread).
#pragma once

#include "mfp/core/error.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mfp::io {

class Expression {
 public:
  // variables: the names an expression may use (for example {"x", "y"}).
  Expression(const std::string& text, const std::vector<std::string>& variables, core::SourceRef where);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  // Evaluates at the given variable values (in the order of `variables`); throws an
  // InputError when the value is not finite.
  double operator()(double x, double y, double z = 0.0) const;
  // True when the expression uses none of the variables.
  bool is_constant() const { return constant_; }
  const std::string& text() const { return text_; }
  const core::SourceRef& where() const { return where_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string text_;
  core::SourceRef where_;
  bool constant_ = false;
};

}  // namespace mfp::io
