#include "multigoal/collision/checked_trajectory.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <memory>

#include "multigoal/planners/plan.h"
#include "multigoal/tasks/task.h"

namespace multigoal::collision {
namespace {

struct Timed {
  std::size_t samples = 0;
  std::size_t in_contact = 0;  // samples the exact referee refuses
};

// Samples a trajectory at 500 Hz (a controller's rate) and counts the samples in contact.
Timed contacts(const trajectory::TimeOptimalTrajectory& t, const PathReferee& referee) {
  Timed out;
  for (const auto& s : t.sampleAtRate(500.0)) {
    ++out.samples;
    if (!referee.world().isValid(kinematics::Configuration(s.q))) ++out.in_contact;
  }
  return out;
}

struct Case {
  const char* task;
  std::size_t query;
};

// The planner's paths on both tasks (RRTConnect*+S, 32 closest goals, 2,000 iterations, seed
// 1, as `multigoal plan` runs them): the time-optimal trajectory with 0.1 rad blends leaves
// the checked path and touches on some of them (cubicle queries 7, 70 and 85; in 7 a finger into a
// shelf board); the checked trajectory never does, at 500 Hz, and is never faster than the
// unchecked one (a smaller blend is slower to take).
TEST(CheckedTrajectory, PlannedPathsOnBothTasksAreTimedClear) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  std::size_t unchecked_contacts = 0, shrunk = 0, cubicle7_contacts = 0;
  for (const Case c : {Case{"cubicle", 7}, Case{"cubicle", 12}, Case{"cubicle", 70},
                       Case{"cubicle", 85}, Case{"vine", 10}, Case{"vine", 50}}) {
    const tasks::Task task = tasks::task(c.task);
    const tasks::TaskContext context = tasks::loadContext(task);
    auto world = std::make_shared<CollisionWorld>(tasks::collisionWorld(task, context, c.query));
    world->setChecker(CollisionWorld::Checker::kSpheres);
    const auto& start = task.queries[c.query].start;
    const goalsets::GoalSet goals = goalsets::select(tasks::goalSet(task, context, c.query),
                                                     goalsets::Selection::kClosest, 32, 1, start);
    const planners::PlanResult r = planners::plan(sampling::makeProblem(world, start, goals),
                                                  planners::plannerId("RRTConnect*+S"),
                                                  planners::Budget::ofIterations(2000), 1);
    ASSERT_TRUE(r.solved()) << c.task << ' ' << c.query;
    const trajectory::Waypoints w(r.path.begin(), r.path.end());
    const PathReferee referee(*world);
    const auto& v = context.model.max_velocity;
    const auto& a = context.model.max_acceleration;

    const trajectory::TimeOptimalTrajectory unchecked(w, v, a);
    const Timed before = contacts(unchecked, referee);
    const CheckedTrajectory checked = checkedTimeOptimal(referee, w, v, a);
    ASSERT_TRUE(checked.trajectory) << checked.problem;
    EXPECT_EQ(checked.problem, "");
    const Timed after = contacts(*checked.trajectory, referee);
    EXPECT_EQ(after.in_contact, 0u) << c.task << " query " << c.query;
    EXPECT_GE(checked.trajectory->duration(), unchecked.duration() * (1.0 - 1e-9));
    if (before.in_contact == 0) {
      EXPECT_EQ(checked.corners_shrunk, 0u) << "a clear trajectory is left as it is";
      EXPECT_EQ(checked.trajectory->duration(), unchecked.duration());
    } else {
      EXPECT_GE(checked.corners_shrunk, 1u);
    }
    std::printf(
        "%s query %zu: %zu of %zu samples in contact unchecked, %zu blends shrunk, "
        "%.4f s -> %.4f s\n",
        c.task, c.query, before.in_contact, before.samples, checked.corners_shrunk,
        unchecked.duration(), checked.trajectory->duration());
    unchecked_contacts += before.in_contact;
    shrunk += checked.corners_shrunk;
    if (std::string(c.task) == "cubicle" && c.query == 7) cubicle7_contacts = before.in_contact;
  }
  // The finding this guards against is real on these paths: without the check they touch.
  EXPECT_GT(cubicle7_contacts, 0u);
  EXPECT_GT(unchecked_contacts, 0u);
  EXPECT_GT(shrunk, 0u);
}

// A path whose own waypoints or segments are in collision is refused, not timed.
TEST(CheckedTrajectory, APathInCollisionIsAProblemNotATrajectory) {
  const tasks::Task task = tasks::task("cubicle");
  const tasks::TaskContext context = tasks::loadContext(task);
  const CollisionWorld world = tasks::collisionWorld(task, context, 0);
  const auto& start = task.queries[0].start;
  kinematics::Configuration blocked = start;
  for (const auto& g : tasks::goalSet(task, context, 0)) {
    if (!world.isValid(g.q)) {
      blocked = g.q;
      break;
    }
  }
  ASSERT_FALSE(world.isValid(blocked));
  const PathReferee referee(world);
  const trajectory::Waypoints w = {start, blocked};
  const CheckedTrajectory checked =
      checkedTimeOptimal(referee, w, context.model.max_velocity, context.model.max_acceleration);
  EXPECT_FALSE(checked.trajectory);
  EXPECT_EQ(checked.problem.rfind("waypoint 1: ", 0), 0u) << checked.problem;
}

}  // namespace
}  // namespace multigoal::collision
