#pragma once
/// \file
/// \brief The best path of a run at a moment of it: the record a planner keeps that is solved
/// once rather than once per checkpoint (the optimiser after each start, the hybrid after each
/// improvement), from which planners::plan reads the best path at each checkpoint.

#include <cstdint>
#include <vector>

#include "multigoal/kinematics/types.h"

namespace multigoal::planners {

struct BestSoFar {
  double time = 0.0;             ///< Seconds since solve() began.
  std::uint64_t iterations = 0;  ///< The planner's iterations by then, in its own count.
  kinematics::Path path;         ///< The best path then; empty: none yet.
};

/// \brief A planner that keeps that record (OptimiserPlanner, HybridPlanner): what
/// planners::plan reads its checkpoints from.
class RecordsBestSoFar {
 public:
  virtual ~RecordsBestSoFar() = default;
  /// \brief The best so far after each start or improvement of the last solve(), in time
  /// order; each entry is recorded before it is told to the intermediate-solution callback.
  virtual const std::vector<BestSoFar>& record() const = 0;
  /// \brief The last solve()'s end: its seconds, iterations and best path.
  virtual const BestSoFar& end() const = 0;
};

}  // namespace multigoal::planners
