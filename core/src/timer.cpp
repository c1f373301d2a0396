#include "mfp/core/timer.hpp"

namespace mfp::core {

void PhaseTimes::add(const std::string& name, double seconds) {
  for (auto& [n, s] : phases) {
    if (n == name) {
      s += seconds;
      return;
    }
  }
  phases.emplace_back(name, seconds);
}

double PhaseTimes::total() const {
  double t = 0.0;
  for (const auto& p : phases) t += p.second;
  return t;
}

double PhaseTimes::get(const std::string& name) const {
  for (const auto& [n, s] : phases)
    if (n == name) return s;
  return 0.0;
}

}  // namespace mfp::core
