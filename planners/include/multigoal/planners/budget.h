#pragma once
/// \file
/// \brief How long a planning run may go: seconds or iterations, checked once, where it is
/// made, and passed the same way to every family.

#include <cstdint>
#include <string>

namespace multigoal::planners {

/// \brief A time budget (seconds) or an iteration budget, never both. With an iteration budget
/// RRTConnect*, the optimiser and the hybrid repeat a run bit for bit for a seed; OMPL's
/// planners count one iteration per evaluation of their termination condition, the optimiser
/// its solver iterations summed over its starts, the hybrid both phases together.
class Budget {
 public:
  /// \brief The longest time budget taken (s, about 11.6 days): OMPL's termination clock
  /// counts nanoseconds in 64 bits, so from about 9.2e9 s on a budget overflowed into an
  /// immediate timeout.
  static constexpr double kMaxSeconds = 1e6;

  /// \brief Why `seconds` is no time budget ("" when it is one): it must be positive, finite
  /// and at most kMaxSeconds. The one rule, read by the CLI, Python and the sweep's spec.
  static std::string secondsProblem(double seconds);

  /// \brief `seconds` of planning; InvalidArgument with secondsProblem() otherwise.
  static Budget ofSeconds(double seconds);
  /// \brief `iterations` (at least 1); InvalidArgument for 0.
  static Budget ofIterations(std::uint64_t iterations);
  /// \brief No bound: the optimiser runs every start (plan() refuses it for other families).
  static Budget unbounded();

  /// \brief One second: the budget of a run nobody sized.
  Budget() = default;

  bool byIterations() const { return iterations_ > 0; }
  bool isUnbounded() const;
  /// \brief The time budget (s); meaningful when !byIterations() (infinite when unbounded).
  double seconds() const { return seconds_; }
  /// \brief The iteration budget; 0 for a time budget.
  std::uint64_t iterations() const { return iterations_; }
  /// \brief The budget in its own unit: iterations, or seconds.
  double total() const;
  /// \brief "iterations" or "seconds": the unit of total() and of a run's checkpoints.
  const char* unit() const { return byIterations() ? "iterations" : "seconds"; }

 private:
  Budget(double seconds, std::uint64_t iterations) : seconds_(seconds), iterations_(iterations) {}
  double seconds_ = 1.0;
  std::uint64_t iterations_ = 0;
};

}  // namespace multigoal::planners
