#include "mfp/io/expression.hpp"

#include <muParser.h>

#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>

namespace mfp::io {

namespace {

// A parser bound to its own variables: muparser evaluates through them, so one parser
// serves one thread at a time.
struct Bound {
  mu::Parser parser;
  double values[3] = {0.0, 0.0, 0.0};
  Bound(const std::string& text, const std::vector<std::string>& variables) {
    parser.DefineConst("pi", std::numbers::pi);
    for (std::size_t i = 0; i < variables.size() && i < 3; ++i) parser.DefineVar(variables[i], &values[i]);
    parser.SetExpr(text);
  }
};

constexpr int kSlots = 64;

// Each thread that evaluates an expression gets a slot number for the life of the process
// (OpenMP's pool keeps its threads, so the numbers stay small).
int thread_slot() {
  static std::atomic<int> next{0};
  thread_local const int slot = next.fetch_add(1);
  return slot;
}

}  // namespace

// One parser per thread slot, made at a thread's first evaluation (only that thread writes
// its slot); threads past kSlots share the first parser under a lock.
struct Expression::Impl {
  std::vector<std::string> variables;
  std::unique_ptr<Bound> shared;
  std::mutex shared_lock;
  std::array<std::unique_ptr<Bound>, kSlots> per_thread;
};

Expression::Expression(const std::string& text, const std::vector<std::string>& variables, core::SourceRef where)
    : impl_(std::make_unique<Impl>()), text_(text), where_(std::move(where)) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw core::InputError(where_, "empty expression");
  impl_->variables = variables;
  try {
    impl_->shared = std::make_unique<Bound>(text, variables);
    // Forces the parse, so that syntax errors and unknown variables surface now.
    const auto& used = impl_->shared->parser.GetUsedVar();
    constant_ = used.empty();
    // A first evaluation completes the parse: unknown tokens surface here, not later.
    (void)impl_->shared->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    std::ostringstream msg;
    msg << "cannot parse expression \"" << text << "\": " << e.GetMsg();
    if (e.GetToken().size() > 0 && e.GetMsg().find(e.GetToken()) == std::string::npos) msg << " ('" << e.GetToken() << "')";
    msg << "; variables are";
    for (const auto& v : variables) msg << ' ' << v;
    msg << " and the constant pi";
    throw core::InputError(where_, msg.str());
  }
}

Expression::~Expression() = default;
Expression::Expression(Expression&& other) noexcept = default;
Expression& Expression::operator=(Expression&& other) noexcept = default;

double Expression::operator()(double x, double y, double z) const {
  double v;
  try {
    auto eval = [&](Bound& b) {
      b.values[0] = x;
      b.values[1] = y;
      b.values[2] = z;
      return b.parser.Eval();
    };
    const int slot = thread_slot();
    if (slot < kSlots) {
      std::unique_ptr<Bound>& mine = impl_->per_thread[static_cast<std::size_t>(slot)];
      if (!mine) mine = std::make_unique<Bound>(text_, impl_->variables);
      v = eval(*mine);
    } else {
      const std::lock_guard<std::mutex> lock(impl_->shared_lock);
      v = eval(*impl_->shared);
    }
  } catch (const mu::Parser::exception_type& e) {
    std::ostringstream msg;
    msg << "cannot evaluate \"" << text_ << "\" at (" << x << ", " << y << "): " << e.GetMsg();
    throw core::InputError(where_, msg.str());
  }
  if (!std::isfinite(v)) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "expression \"" << text_ << "\" is not finite (" << v << ") at (x, y) = (" << x << ", " << y << ")";
    throw core::InputError(where_, msg.str());
  }
  return v;
}

}  // namespace mfp::io
