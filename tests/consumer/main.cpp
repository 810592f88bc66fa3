// A user's program built against the installed multigoal package.
#include <cstdio>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"

int main() {
  using namespace multigoal;
  const kinematics::UrModel ur5 = kinematics::urModel("ur5");
  kinematics::Configuration q;
  q << 0.3, -1.2, 1.0, -0.9, 1.1, 0.4;
  const kinematics::Pose X_BF = kinematics::flangePose(ur5, q);
  const auto ik = kinematics::inverseKinematics(ur5, X_BF);
  const auto goals =
      goalsets::computeGoalConfigurations(ur5, goalsets::jointLimitProfile("cubicle"), {X_BF});
  std::printf("consumer: %d IK solutions, %zu goals\n", ik.count, goals.size());
  return ik.count == 8 && goals.size() == 256 ? 0 : 1;
}
