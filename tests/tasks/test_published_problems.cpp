// MotionBenchMaker's published UR5 problems (tests/fixtures/published/), read as they are
// distributed: every problem of the box and cage scenarios imports unedited, each request's
// start, planning time and scaling as the file says, each joint goal inside the goal set that
// its pose gives, and the problems plan. The robot is bare to its flange (the `flange` tool);
// tests/collision/test_urdf_fragment.cpp plans them with their own Robotiq gripper.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "multigoal/kinematics/pose.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task.h"
#include "tasks/holds_equivalent.h"

namespace multigoal::tasks {
namespace {

const std::string kProblems = std::string(MULTIGOAL_PUBLISHED_DIR) + "/problems";

// The URDF's offset_joint (ur5_robotiq85.urdf): base_link at (0, 0, 0.9144) m in the scene's
// world, turned 1.57 rad (not quite pi/2) about z.
Pose urdfBase() {
  Pose X_WB = Pose::Identity();
  X_WB.linear() = Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.9144);
  return X_WB;
}

using multigoal::tests::holdsEquivalent;

TEST(PublishedProblems, TheArchiveIsTheOnePublished) {
  EXPECT_EQ(std::string(MULTIGOAL_PUBLISHED_SHA256),
            "d22fadbccbcf93414769e0faf923ec1f55c35c03b3de1485c02c80cf4d4927cb");
}

TEST(PublishedProblems, EveryProblemImportsWithItsRequestAsWrittenAndItsGoalInItsGoalSet) {
  for (const char* scenario : {"box_ur5", "cage_ur5"}) {
    SCOPED_TRACE(scenario);
    const std::string dir = kProblems + "/" + scenario;
    std::vector<std::string> notes;
    const Task t = importMotionBenchMaker(dir, "ur5", "flange", "full", urdfBase(),
                                          BaseFrame::kBaseLink, &notes);
    ASSERT_EQ(t.queries.size(), 100u);
    // Every scene's allowed_collision_matrix pairs links of the arm and its gripper only (the
    // SRDF's disabled pairs): no contact with an object is allowed, and the note says so.
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].rfind("allowed_collision_matrix of 100 scene(s): 0 body-object", 0), 0u)
        << notes[0];
    ASSERT_EQ(t.scenes.size(), 100u);
    const TaskContext context = loadContext(t);
    int goals_free = 0;
    for (std::size_t k = 0; k < t.queries.size(); ++k) {
      const Query& q = t.queries[k];
      const std::string scene = dir + "/scene" + q.id + ".yaml";
      const std::string request = dir + "/request" + q.id + ".yaml";
      const PlanRequest r = readMotionPlanRequest(request, scene);
      EXPECT_TRUE(q.allowed_contacts.empty()) << scene;
      // Every request of both scenarios: 60 s to plan, both scaling factors unset (0: 1).
      EXPECT_EQ(r.allowed_planning_time, 60.0) << request;
      EXPECT_EQ(r.velocity_scaling, 1.0) << request;
      EXPECT_EQ(r.acceleration_scaling, 1.0) << request;
      EXPECT_FALSE(r.start_from_scene) << request;
      EXPECT_EQ(q.start, r.start) << request;
      ASSERT_EQ(r.joint_goals.size(), 1u) << request;
      // The joint goal is its pose's goal set's: the pose reached the way the file reaches it.
      const goalsets::GoalSet goals = goalSet(t, context, k);
      EXPECT_TRUE(holdsEquivalent(goals, r.joint_goals.front())) << request;
      EXPECT_GE(goals.size(), 8u) << request;  // the 8 IK branches at least once each
      const collision::CollisionWorld world = collisionWorld(t, context, k);
      EXPECT_TRUE(world.isValid(q.start)) << request;
      goals_free += world.isValid(r.joint_goals.front()) ? 1 : 0;
    }
    // The file's goal configuration is collision-free in our world (the arm's capsules, which
    // err on the large side of its meshes, without the gripper) on most problems: 100 of the
    // box's and 96 of the cage's on 2026-12-25 (the property goals_free_SCENARIO says).
    EXPECT_GE(goals_free, 90) << goals_free << " of 100";
    RecordProperty(std::string("goals_free_") + scenario, goals_free);
  }
}

// One published scene's matrix through the bare arm: of its true entries, 5 pair two arm links
// that have bodies here (base-shoulder, shoulder-upper arm, upper arm-forearm, forearm-wrist 1,
// wrist 1-wrist 2: adjacent, never checked anyway); the others name the gripper's links, which
// the flange tool has not, the pedestal's box_link, and wrist_3_link and ee_link, which move
// with the flange, where the UR5's own bodies have none.
TEST(PublishedProblems, TheirAllowedCollisionMatrixNamesTheArmAndGripperLinks) {
  const std::string scene = kProblems + "/box_ur5/scene0001.yaml";
  const collision::AllowedCollisionMatrix matrix = collision::loadAllowedCollisionMatrix(scene);
  ASSERT_EQ(matrix.names.size(), 20u);
  int allowed = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    for (std::size_t j = i + 1; j < 20; ++j) allowed += matrix.enabled[i][j];
  }
  EXPECT_EQ(allowed, 90);
  EXPECT_TRUE(matrix.defaults.empty());
  const MatrixContacts m =
      matrixContacts(matrix, collision::robotGeometry("ur5"), collision::tool("flange"),
                     collision::loadScene(scene), "");
  EXPECT_TRUE(m.contacts.empty());
  EXPECT_EQ(m.self_pairs, 5u);
  EXPECT_EQ(m.unmatched.size(), 14u);
  EXPECT_EQ(m.unmatched.front(), "box_link");
}

// One problem of each scenario planned as `plan` would, with the 32 closest collision-free goal
// configurations, RRTConnect*+S on an iteration budget: a path from the file's start to a goal
// configuration of the request's pose, passed by the exact referee.
TEST(PublishedProblems, PlanWithTheirGoalSets) {
  for (const auto& [scenario, k] :
       {std::pair{"box_ur5", std::size_t{0}}, std::pair{"cage_ur5", std::size_t{0}}}) {
    SCOPED_TRACE(scenario);
    const Task t = importMotionBenchMaker(kProblems + "/" + scenario, "ur5", "flange", "full",
                                          urdfBase(), BaseFrame::kBaseLink);
    const TaskContext context = loadContext(t);
    planners::GoalChoice choice;
    const planners::PreparedQuery query =
        planners::prepareQuery(t, context, k, choice, collision::CollisionWorld::Checker::kSpheres);
    ASSERT_EQ(query.goals.size(), 32u);
    const planners::PlanResult r = planners::plan(query, planners::plannerId("RRTConnect*+S"),
                                                  planners::Budget::ofIterations(20000));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(r.path.front(), t.queries[k].start);
    EXPECT_TRUE(holdsEquivalent(goalSet(t, context, k), r.path.back()));
    EXPECT_EQ(r.referee_rejections, 0);
  }
}

}  // namespace
}  // namespace multigoal::tasks
