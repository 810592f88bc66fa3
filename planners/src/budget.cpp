#include "multigoal/planners/budget.h"

#include <cmath>
#include <limits>

#include "multigoal/core/errors.h"

namespace multigoal::planners {

std::string Budget::secondsProblem(double seconds) {
  if (!std::isfinite(seconds) || !(seconds > 0.0)) return "is not a positive number of seconds";
  if (seconds > kMaxSeconds) return "is more than the longest budget, 1e6 s";
  return "";
}

Budget Budget::ofSeconds(double seconds) {
  if (const std::string why = secondsProblem(seconds); !why.empty()) {
    throw InvalidArgument("time budget " + std::to_string(seconds) + " " + why);
  }
  return Budget(seconds, 0);
}

Budget Budget::ofIterations(std::uint64_t iterations) {
  if (iterations == 0) throw InvalidArgument("iteration budget: must be at least 1");
  return Budget(0.0, iterations);
}

Budget Budget::unbounded() { return Budget(std::numeric_limits<double>::infinity(), 0); }

bool Budget::isUnbounded() const { return !byIterations() && std::isinf(seconds_); }

double Budget::total() const {
  return byIterations() ? static_cast<double>(iterations_) : seconds_;
}

}  // namespace multigoal::planners
