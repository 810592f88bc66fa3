#include "goal_counts.h"

#include "multigoal/core/data_paths.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/forward_kinematics.h"

std::size_t cubicleGoalCount() {
  using namespace multigoal;
  const kinematics::UrModel ur5 = kinematics::urModel("ur5");
  kinematics::Configuration q;
  q << 0.3, -1.2, 1.0, -0.9, 1.1, 0.4;
  return goalsets::computeGoalConfigurations(ur5, goalsets::jointLimitProfile("cubicle"),
                                             {kinematics::flangePose(ur5, q)})
      .size();
}

std::string multigoalData() { return multigoal::dataDirectory(); }
