// A user's program built against the installed multigoal package.
#include <cstdio>

#include "multigoal/core/data_paths.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/planners/plan.h"

int main() {
  using namespace multigoal;
  const kinematics::UrModel ur5 = kinematics::urModel("ur5");
  kinematics::Configuration q;
  q << 0.3, -1.2, 1.0, -0.9, 1.1, 0.4;
  const kinematics::Pose X_BF = kinematics::flangePose(ur5, q);
  const auto ik = kinematics::inverseKinematics(ur5, X_BF);
  const auto goals =
      goalsets::computeGoalConfigurations(ur5, goalsets::jointLimitProfile("cubicle"), {X_BF});
  // A run on the one road, as the README shows it: the query built, then planned.
  const tasks::Task task = tasks::task("cubicle");
  const tasks::TaskContext context = tasks::loadContext(task);
  const planners::GoalChoice choice;  // 32 closest collision-free, seed 1
  const auto query = planners::prepareQuery(task, context, 12, choice,
                                            collision::CollisionWorld::Checker::kSpheres);
  const planners::PlanResult r = planners::plan(query, planners::plannerId("RRTConnect*+S"),
                                                planners::Budget::ofIterations(3000));
  std::printf("consumer: %d IK solutions, %zu goals; planned %s, %.3f rad to rank %d\ndata: %s\n",
              ik.count, goals.size(), r.solved() ? "solved" : "no path", r.length, r.goal.rank,
              dataDirectory().c_str());
  return ik.count == 8 && goals.size() == 256 && r.solved() ? 0 : 1;
}
