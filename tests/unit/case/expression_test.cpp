#include "mfp/io/expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

namespace mfp::io {
namespace {

const core::SourceRef kRef{"case.yaml", 7, 5, "metric.h"};

TEST(Expression, EvaluatesWithXYAndPi) {
  const Expression e("2*pi^2*sin(pi*x)*sin(pi*y)", {"x", "y"}, kRef);
  EXPECT_NEAR(e(0.5, 0.5), 2 * std::numbers::pi * std::numbers::pi, 1e-12);
  EXPECT_FALSE(e.is_constant());
  EXPECT_TRUE(Expression("0.02", {"x", "y"}, kRef).is_constant());
}

// The generator evaluates metric expressions from several threads at once: each thread gets
// its own parser, so the values are those of one thread (a shared parser's bound variables
// would be overwritten between threads and give values at other points).
TEST(Expression, GivesTheSameValuesFromSeveralThreadsAtOnce) {
  const Expression e("0.01 + 0.05*sqrt((x-0.3)^2 + y^2) + 0.001*sin(40*x*y)", {"x", "y"}, kRef);
  constexpr int kPoints = 20000;
  auto point = [](int k) { return std::pair<double, double>{std::fmod(0.37 * k, 1.0), std::fmod(0.61 * k, 1.0)}; };
  std::vector<double> want(kPoints);
  for (int k = 0; k < kPoints; ++k) want[static_cast<std::size_t>(k)] = e(point(k).first, point(k).second);
  std::vector<std::vector<double>> got(4, std::vector<double>(kPoints));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kPoints; ++k) got[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = e(point(k).first, point(k).second);
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(got[static_cast<std::size_t>(t)], want) << "thread " << t;
}

TEST(Expression, UnknownVariableIsAnError) {
  try {
    Expression("x + z", {"x", "y"}, kRef);
    FAIL();
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("case.yaml:7:5: metric.h: ", 0), 0u) << what;
    EXPECT_NE(what.find("z"), std::string::npos) << what;
  }
}

TEST(Expression, SyntaxErrorIsAnError) {
  EXPECT_THROW(Expression("0.1 + * y", {"x", "y"}, kRef), core::InputError);
  EXPECT_THROW(Expression("sin(x", {"x", "y"}, kRef), core::InputError);
  EXPECT_THROW(Expression("", {"x", "y"}, kRef), core::InputError);
}

TEST(Expression, NonFiniteValueNamesThePoint) {
  const Expression e("1/x", {"x", "y"}, kRef);
  EXPECT_DOUBLE_EQ(e(2, 0), 0.5);
  try {
    e(0, 0.25);
    FAIL();
  } catch (const core::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("(x, y) = (0, 0.25)"), std::string::npos) << err.what();
  }
  EXPECT_THROW(Expression("sqrt(x)", {"x", "y"}, kRef)(-1, 0), core::InputError);
}

}  // namespace
}  // namespace mfp::io
