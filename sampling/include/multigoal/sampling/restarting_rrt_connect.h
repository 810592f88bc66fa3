#pragma once
/// \file
/// \brief The paper's non-optimising baselines: OMPL's RRTConnect followed by OMPL's
/// PathSimplifier (RRTConnect+S), and the same repeated until the budget runs out, keeping the
/// best path (MRRTConnect+S).

#include <ompl/base/Planner.h>
#include <cstdint>
#include <functional>

namespace multigoal::sampling {

class RestartingRRTConnect : public ompl::base::Planner {
 public:
  /// \brief `seed` seeds the path simplifier's generator (the state samplers are seeded on
  /// the space: seedStateSamplers).
  RestartingRRTConnect(const ompl::base::SpaceInformationPtr& si, bool restart,
                       std::uint64_t seed = 1);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

 private:
  bool restart_;
  std::uint64_t seed_;
  double best_cost_;
  int runs_ = 0;
};

}  // namespace multigoal::sampling
