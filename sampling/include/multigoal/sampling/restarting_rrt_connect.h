#pragma once
/// \file
/// \brief The paper's non-optimising baselines: OMPL's RRTConnect followed by OMPL's
/// PathSimplifier (RRTConnect+S), and the same repeated until the budget runs out, keeping the
/// best path (MRRTConnect+S).

#include <ompl/base/Planner.h>
#include <functional>

namespace multigoal::sampling {

class RestartingRRTConnect : public ompl::base::Planner {
 public:
  RestartingRRTConnect(const ompl::base::SpaceInformationPtr& si, bool restart);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

 private:
  bool restart_;
  double best_cost_;
  int runs_ = 0;
};

}  // namespace multigoal::sampling
