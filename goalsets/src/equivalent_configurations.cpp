#include "multigoal/goalsets/equivalent_configurations.h"

#include <cmath>

namespace multigoal::goalsets {
namespace {
constexpr double kTwoPi = 2.0 * M_PI;
}

std::array<std::vector<int>, kinematics::kNumJoints> equivalentShifts(const Configuration& q,
                                                                      const JointLimits& limits) {
  std::array<std::vector<int>, kinematics::kNumJoints> shifts;
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    // Candidates from the real-valued bounds, then each checked on the value actually computed,
    // so rounding can never admit a value outside the half-open interval.
    const double k_lo = std::floor((limits.lower[i] - q[i]) / kTwoPi);
    const double k_hi = std::ceil((limits.upper[i] - q[i]) / kTwoPi);
    for (double k = k_lo; k <= k_hi; k += 1.0) {
      const double v = q[i] + kTwoPi * k;
      if (v >= limits.lower[i] && v < limits.upper[i]) {
        shifts[static_cast<std::size_t>(i)].push_back(static_cast<int>(k));
      }
    }
  }
  return shifts;
}

long long equivalentCount(const Configuration& q, const JointLimits& limits) {
  long long count = 1;
  for (const auto& s : equivalentShifts(q, limits)) count *= static_cast<long long>(s.size());
  return count;
}

std::vector<Configuration> equivalentConfigurations(const Configuration& q,
                                                    const JointLimits& limits) {
  const auto shifts = equivalentShifts(q, limits);
  std::vector<Configuration> out;
  const long long total = equivalentCount(q, limits);
  if (total == 0) return out;
  out.reserve(static_cast<std::size_t>(total));
  std::array<std::size_t, kinematics::kNumJoints> digit{};
  for (long long n = 0; n < total; ++n) {
    Configuration c;
    for (std::size_t i = 0; i < kinematics::kNumJoints; ++i) {
      c[static_cast<int>(i)] = q[static_cast<int>(i)] + kTwoPi * shifts[i][digit[i]];
    }
    out.push_back(c);
    // Odometer increment, joint 6 fastest.
    for (std::size_t i = kinematics::kNumJoints; i-- > 0;) {
      if (++digit[i] < shifts[i].size()) break;
      digit[i] = 0;
    }
  }
  return out;
}

}  // namespace multigoal::goalsets
