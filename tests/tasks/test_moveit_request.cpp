#include "multigoal/tasks/moveit_request.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"
#include "scratch_dir.h"
#include "tasks/holds_equivalent.h"

namespace multigoal::tasks {
namespace {

const std::string kFixtures = std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/motion_bench_maker";

// The fixtures' base: base_link at (0, 0, 0.5) turned pi/2 about z in the scene's world.
Pose fixtureBase() {
  Pose X_WB = Pose::Identity();
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(0, 0, 0.5);
  return X_WB;
}

Configuration goalConfiguration() {
  Configuration q;
  q << 0.3, -1.2, 1.4, -1.8, -1.57, 0.2;
  return q;
}

using multigoal::tests::holdsEquivalent;

// base_link is the DH base turned by pi about z: at q = 0 the arm reaches along -x of the DH
// frame and along +x of base_link, the same point seen both ways.
TEST(BaseFrame, BaseLinkIsTheDhBaseTurnedByPiAboutZ) {
  const auto model = kinematics::urModel("ur5");
  const Eigen::Vector3d p_D = kinematics::flangePose(model, Configuration::Zero()).translation();
  EXPECT_LT(p_D.x(), -0.8);
  const Pose X_BD = dhBaseInScene(Pose::Identity(), BaseFrame::kBaseLink);  // D in base_link
  const Eigen::Vector3d p_B = X_BD * p_D;
  EXPECT_NEAR(p_B.x(), -p_D.x(), 1e-12);
  EXPECT_NEAR(p_B.y(), -p_D.y(), 1e-12);
  EXPECT_NEAR(p_B.z(), p_D.z(), 1e-12);
  EXPECT_TRUE(dhBaseInScene(fixtureBase(), BaseFrame::kDh).isApprox(fixtureBase()));
  EXPECT_EQ(parseBaseFrame("base_link"), BaseFrame::kBaseLink);
  EXPECT_EQ(parseBaseFrame("dh"), BaseFrame::kDh);
  EXPECT_FALSE(parseBaseFrame("tool0"));
}

TEST(MotionPlanRequest, ReadsJointAndPoseGoalsByJointName) {
  const PlanRequest joint = readMotionPlanRequest(kFixtures + "/request0001.yaml");
  Configuration start;
  start << 0.9, -1.6, 1.6, -1.57, -1.57, 0.0;
  EXPECT_EQ(joint.start, start);  // the gripper's joint left out
  ASSERT_EQ(joint.joint_goals.size(), 1u);
  EXPECT_EQ(joint.joint_goals[0], goalConfiguration());  // given out of order, read by name
  EXPECT_TRUE(joint.flange_goals.empty());

  const PlanRequest pose = readMotionPlanRequest(kFixtures + "/request0002.yaml");
  EXPECT_EQ(pose.start, start);  // prefixed names
  ASSERT_EQ(pose.flange_goals.size(), 1u);
  const Pose X_WF = dhBaseInScene(fixtureBase(), BaseFrame::kBaseLink) *
                    kinematics::flangePose(kinematics::urModel("ur5"), goalConfiguration());
  EXPECT_LT(kinematics::translationError(pose.flange_goals[0].X, X_WF), 1e-9);
  EXPECT_LT(kinematics::rotationError(pose.flange_goals[0].X, X_WF), 1e-9);
  EXPECT_EQ(pose.flange_goals[0].frame, GoalFrame::kScene);  // frame_id world: the scene's frame
}

// A pose goal in base_link (header.frame_id) is the flange pose turned by pi about z from the
// DH frame's, whatever the base pose: the query's goal is the configuration's pose.
TEST(MotionPlanRequest, APoseGoalInBaseLinkIsTheDhPoseTurnedByPi) {
  const auto model = kinematics::urModel("ur5");
  const Pose X_DF = kinematics::flangePose(model, goalConfiguration());
  const Pose X_BF = dhBaseInScene(Pose::Identity(), BaseFrame::kBaseLink) * X_DF;
  const Eigen::Quaterniond r(X_BF.linear());
  const Eigen::Vector3d p = X_BF.translation();
  char text[1024];
  std::snprintf(text, sizeof text,
                "start_state: {joint_state: {name: [shoulder_pan_joint, shoulder_lift_joint, "
                "elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint], position: [0.9, -1.6, "
                "1.6, -1.57, -1.57, 0]}}\n"
                "goal_constraints:\n"
                "- position_constraints: [{header: {frame_id: base_link}, link_name: tool0,\n"
                "    constraint_region: {primitive_poses: [{position: [%.17g, %.17g, %.17g]}]}}]\n"
                "  orientation_constraints: [{header: {frame_id: /base_link}, link_name: tool0,\n"
                "    orientation: [%.17g, %.17g, %.17g, %.17g]}]\n",
                p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w());
  const auto path = multigoal::tests::scratchDir() / "request_base_link.yaml";
  std::ofstream(path) << text;
  const PlanRequest request = readMotionPlanRequest(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(request.flange_goals.size(), 1u);
  EXPECT_EQ(request.flange_goals[0].frame, GoalFrame::kBaseLink);
  const collision::Tool tool = collision::tool("gripper");
  // A base pose far off changes nothing: the goal is relative to the robot.
  const Query q = requestQuery(request, model, tool, fixtureBase().inverse());
  ASSERT_EQ(q.goal_poses.size(), 1u);
  const Pose expected = X_DF * tool.X_FT;
  EXPECT_LT(kinematics::translationError(q.goal_poses[0].X_WT, expected), 1e-9);
  EXPECT_LT(kinematics::rotationError(q.goal_poses[0].X_WT, expected), 1e-9);
}

// The directory as a task: each scene seen from the robot's base, each goal the pose of the
// tool centre point, so that the goal set holds the request's joint goal and every other way
// to its pose; the pose goal, given in the world through base_link, lands on the same
// configuration's pose.
TEST(MotionBenchMaker, ImportsADirectoryAsATaskWithWholeGoalSets) {
  const Task t = importMotionBenchMaker(kFixtures, "ur5", "gripper", "full", fixtureBase(),
                                        BaseFrame::kBaseLink);
  ASSERT_EQ(t.queries.size(), 2u);
  ASSERT_EQ(t.scenes.size(), 2u);
  EXPECT_EQ(t.name, "motion_bench_maker");
  EXPECT_EQ(t.queries[0].id, "0001");
  EXPECT_EQ(t.queries[1].scene, 1);
  // The crate at world (-1, 1, 0.5) is at DH (-1, -1, 0): base_link turned by pi/2, then pi.
  const Eigen::Vector3d crate = t.scenes[0].objects.at(0).X_WS.translation();
  EXPECT_LT((crate - Eigen::Vector3d(-1.0, -1.0, 0.0)).norm(), 1e-12) << crate.transpose();
  const TaskContext c = loadContext(t);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto goals = goalSet(t, c, k);
    EXPECT_GT(goals.size(), 8u) << k;  // IK branches times equivalents
    EXPECT_TRUE(holdsEquivalent(goals, goalConfiguration())) << k;
    EXPECT_TRUE(collisionWorld(t, c, k).isValid(t.queries[k].start)) << k;
  }
  // The same pose through a DH base pose: the same goal set.
  const Task dh =
      importMotionBenchMaker(kFixtures, "ur5", "gripper", "full",
                             dhBaseInScene(fixtureBase(), BaseFrame::kBaseLink), BaseFrame::kDh);
  EXPECT_EQ(goalSet(dh, loadContext(dh), 1).size(), goalSet(t, c, 1).size());
}

// A matrix of `names` with these pairs true.
collision::AllowedCollisionMatrix matrixOf(
    const std::vector<std::string>& names,
    const std::vector<std::pair<std::string, std::string>>& allowed) {
  collision::AllowedCollisionMatrix m;
  m.names = names;
  m.enabled.assign(names.size(), std::vector<char>(names.size(), 0));
  const auto at = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  for (const auto& [a, b] : allowed) m.enabled[at(a)][at(b)] = m.enabled[at(b)][at(a)] = 1;
  return m;
}

// The matrix's names as MoveIt's: objects by their MoveIt id (every primitive of one, and no
// other object that only looks like a part), tool bodies by the link they come from, the
// arm's bodies by the UR link (with the joints' prefix) of the DH frame they move with, never
// by our body names (an object may be called `base`). Body-object entries are allowed
// contacts; link-link entries are counted and left to the models' own pairs; names of nothing
// are said.
TEST(AllowedCollisionMatrix, BodyObjectEntriesBecomeAllowedContacts) {
  const collision::RobotGeometry arm = collision::robotGeometry("ur5");
  collision::Tool tool;
  for (const char* name : {"finger_link", "finger_link/2"}) {
    collision::Body b;
    b.name = name;
    b.link = 6;
    b.shape = collision::Shape::sphere(0.01);
    tool.bodies.push_back(b);
  }
  collision::Scene scene;
  for (const auto& [id, moveit_id] :
       {std::pair{"Cube1", ""}, std::pair{"bin", "bin"}, std::pair{"bin/1", "bin"},
        std::pair{"bin/2", "bin/2"}, std::pair{"base", "base"}}) {
    collision::SceneObject o;
    o.id = id;
    o.moveit_id = moveit_id;
    o.shape = collision::Shape::sphere(0.1);
    scene.objects.push_back(o);
  }
  const collision::AllowedCollisionMatrix matrix =
      matrixOf({"finger_link", "Cube1", "ur5_wrist_1_link", "bin", "ur5_shoulder_link",
                "ur5_upper_arm_link", "box_link", "ur5_base_link", "base", "wrist2"},
               {{"finger_link", "Cube1"},
                {"ur5_wrist_1_link", "bin"},
                {"ur5_shoulder_link", "ur5_upper_arm_link"},
                {"box_link", "ur5_base_link"},
                {"Cube1", "bin"},
                {"base", "Cube1"},
                {"wrist2", "Cube1"}});
  const MatrixContacts m = matrixContacts(matrix, arm, tool, scene, "ur5_");
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  // wrist_1_link moves with DH frame 4, whose body is the wrist-2 housing `wrist2`; `bin/2` is
  // an object of its own, `base` an object, not the arm's base; `wrist2` names no link.
  EXPECT_EQ(m.contacts, (Pairs{{"wrist2", "bin"},
                               {"wrist2", "bin/1"},
                               {"finger_link", "Cube1"},
                               {"finger_link/2", "Cube1"}}));
  EXPECT_EQ(m.self_pairs, 1u);
  EXPECT_EQ(m.unmatched, (std::vector<std::string>{"box_link", "wrist2"}));
  // Without the prefix the arm's link names are nobody's.
  EXPECT_EQ(matrixContacts(matrix, arm, tool, scene, "").unmatched,
            (std::vector<std::string>{"ur5_wrist_1_link", "ur5_shoulder_link", "ur5_upper_arm_link",
                                      "box_link", "ur5_base_link", "wrist2"}));
  // A default entry of true: the object with every body.
  collision::AllowedCollisionMatrix always;
  always.defaults = {{"Cube1", true}};
  const MatrixContacts all = matrixContacts(always, arm, tool, scene, "");
  EXPECT_EQ(all.contacts.size(), arm.bodies.size() + tool.bodies.size());
}

// allowed_planning_time and the scaling factors as MoveIt reads them (0: unset), and the start
// from the scene's robot_state where the request names no arm joint (MoveIt plans from the
// scene's state with the request's applied over it).
TEST(MotionPlanRequest, ReadsTheBudgetTheScalingAndTheScenesStart) {
  const PlanRequest fixture = readMotionPlanRequest(kFixtures + "/request0001.yaml");
  EXPECT_EQ(fixture.allowed_planning_time, 1.0);
  EXPECT_EQ(fixture.velocity_scaling, 1.0);  // not given
  EXPECT_FALSE(fixture.start_from_scene);
  const auto dir = multigoal::tests::scratchDir() / "scaling";
  std::filesystem::create_directories(dir);
  const std::string goal =
      "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: 1.4}, "
      "{joint_name: shoulder_pan_joint, position: 0.3}, {joint_name: shoulder_lift_joint, "
      "position: -1.2}, {joint_name: wrist_1_joint, position: -1.8}, {joint_name: wrist_2_joint, "
      "position: -1.57}, {joint_name: wrist_3_joint, position: 0.2}]}]\n";
  const std::string request = (dir / "request.yaml").string();
  std::ofstream(request) << "allowed_planning_time: 0\nmax_velocity_scaling_factor: 0.5\n"
                            "max_acceleration_scaling_factor: 0\n"
                         << "start_state: {joint_state: {name: [finger], position: [0.04]}}\n"
                         << goal;
  const std::string scene = (dir / "scene.yaml").string();
  std::ofstream(scene) << "robot_state:\n  joint_state:\n    name: [ur5_wrist_3_joint, "
                          "ur5_shoulder_pan_joint, ur5_shoulder_lift_joint, ur5_elbow_joint, "
                          "ur5_wrist_1_joint, ur5_wrist_2_joint, finger]\n"
                          "    position: [0.6, 0.1, -1.5, 1.2, -1.3, -1.57, 0]\n"
                          "world: {collision_objects: []}\n";
  const PlanRequest r = readMotionPlanRequest(request, scene);
  EXPECT_EQ(r.allowed_planning_time, 0.0);  // unset: the caller's budget
  EXPECT_EQ(r.velocity_scaling, 0.5);
  EXPECT_EQ(r.acceleration_scaling, 1.0);  // 0 is unset, and MoveIt's 1
  EXPECT_EQ(r.velocity_scaling_line, 2);   // for the caller's messages
  EXPECT_EQ(r.acceleration_scaling_line, 3);
  EXPECT_TRUE(r.start_from_scene);
  Configuration expected;
  expected << 0.1, -1.5, 1.2, -1.3, -1.57, 0.6;  // by name, the prefix allowed
  EXPECT_EQ(r.start, expected);
  // A request's own start wins over the scene's.
  EXPECT_EQ(readMotionPlanRequest(kFixtures + "/request0001.yaml", scene).start, fixture.start);
  // A robot_state that is not a robot state is the scene's error, at its line.
  std::ofstream(scene) << "world: {collision_objects: []}\nrobot_state: [1, 2, 3]\n";
  try {
    readMotionPlanRequest(request, scene);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(scene + ":2: robot_state: expected a robot state", 0), 0u)
        << e.what();
  }
  // A scene without an arm in its robot_state names both files' problem in the request's.
  std::ofstream(scene) << "robot_state: {joint_state: {name: [finger], position: [0]}}\n"
                          "world: {collision_objects: []}\n";
  try {
    readMotionPlanRequest(request, scene);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(request + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start_state: names no arm joint, and the scene " + scene +
                                         " has no robot_state naming the arm's joints"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Bad requests and directories: DataError naming the file, the line and the key.
TEST(MotionPlanRequest, BadInputNamesTheFileAndTheKey) {
  const auto dir = multigoal::tests::scratchDir() / "request";
  std::filesystem::create_directories(dir);
  const std::string start =
      "start_state:\n  joint_state:\n    name: [shoulder_pan_joint, shoulder_lift_joint, "
      "elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]\n    position: [0, 0, 0, 0, 0, "
      "0]\n";
  const std::string pose_goal =
      "goal_constraints:\n- position_constraints:\n  - link_name: LINK\n    constraint_region:\n"
      "      primitive_poses:\n      - position: [0.3, 0.1, 0.4]\n  orientation_constraints:\n"
      "  - {link_name: tool0, orientation: [0, 0, 0, 1]}\n";
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {start, "missing key 'goal_constraints'"},
           {start + "goal_constraints: []\n", "the request has no goal"},
           {"start_state:\n  joint_state:\n    name: [shoulder_pan_joint]\n    position: [0]\n"
            "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: 0}]}]\n",
            "start_state.joint_state: no value for joint shoulder_lift_joint"},
           {start + "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: "
                    "0}]}]\n",
            "goal_constraints[0].joint_constraints: no value for joint shoulder_pan_joint"},
           {start + "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: "
                    "nan}]}]\n",
            "goal_constraints[0].joint_constraints[0].position"},
           {start + "goal_constraints: [{name: x}]\n",
            "goal_constraints[0]: neither joint constraints nor a pose goal"},
           {start + std::string(pose_goal).replace(pose_goal.find("LINK"), 4, "ee_link"),
            "link 'ee_link': only the flange, tool0, is understood"},
           {start + "goal_constraints:\n- position_constraints:\n  - link_name: tool0\n",
            "a pose goal needs orientation_constraints"},
           {start + std::string(pose_goal).replace(pose_goal.find("LINK"), 4,
                                                   "tool0\n    header: {frame_id: wrist_3_link}"),
            "a goal in the robot's frame 'wrist_3_link' is not understood"},
           {start + std::string(pose_goal)
                        .replace(pose_goal.find("LINK"), 4, "tool0")
                        .replace(pose_goal.find("[0, 0, 0, 1]") + 1, 12, "[0, 0, 0, 0]"),
            "orientation: the quaternion is zero"},
           {start + "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: "
                    "1e308}]}]\n",
            "joint 'elbow_joint' is beyond 100 rad"},
           {start + "goal_constraints: {a: 1}\n", "goal_constraints: expected a list of goals"},
           {start + "goal_constraints: [{position_constraints: {link_name: tool0}}]\n",
            "goal_constraints[0].position_constraints: expected a list"},
           {"motion_plan_request: 5\n", "motion_plan_request: expected a MotionPlanRequest map"},
           {"goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, position: 0}]}]\n",
            "start_state: missing, and no planning scene is given whose robot_state would be "
            "the start"},
           {"start_state: {joint_state: {name: [gripper_joint], position: [0]}}\n",
            "start_state: names no arm joint, and no planning scene"},
           {start + "allowed_planning_time: -1\n", "allowed_planning_time: must be in [0, 1e6] s"},
           {start + "allowed_planning_time: .nan\n", "allowed_planning_time"},
           {start + "max_velocity_scaling_factor: 1.5\n",
            "max_velocity_scaling_factor: must be in [0, 1]"},
           {start + "max_acceleration_scaling_factor: -0.1\n",
            "max_acceleration_scaling_factor: must be in [0, 1]"},
       }) {
    const std::string path = (dir / "request.yaml").string();
    std::ofstream(path) << text;
    try {
      readMotionPlanRequest(path);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const DataError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
  }
  // Queries a task could not hold: a start in self-collision (the elbow folded), a goal out of
  // reach; and one problem under two numbers.
  const std::string fixtures = kFixtures + "/scene0001.yaml";
  const auto importError = [&] {
    try {
      importMotionBenchMaker(dir.string(), "ur5", "gripper", "full", Pose::Identity(),
                             BaseFrame::kDh);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::filesystem::remove(dir / "request.yaml");
  std::filesystem::copy_file(fixtures, dir / "scene0001.yaml");
  const std::string request = (dir / "request0001.yaml").string();
  std::ofstream(request) << std::string(start).replace(start.find("0, 0, 0, 0, 0, 0"), 16,
                                                       "0, 0, 3.14159, 0, 0, 0")
                         << "goal_constraints: [{joint_constraints: [{joint_name: elbow_joint, "
                            "position: 0}, {joint_name: shoulder_pan_joint, position: 0}, "
                            "{joint_name: shoulder_lift_joint, position: -1.5}, {joint_name: "
                            "wrist_1_joint, position: 0}, {joint_name: wrist_2_joint, position: "
                            "0}, {joint_name: wrist_3_joint, position: 0}]}]\n";
  EXPECT_NE(importError().find(request + ": start_state: start configuration is invalid"),
            std::string::npos)
      << importError();
  std::string far = std::string(pose_goal).replace(pose_goal.find("LINK"), 4, "tool0");
  far.replace(far.find("[0.3, 0.1, 0.4]"), 15, "[0.3, 0.1, 5.0]");
  std::ofstream(request) << start << far;
  EXPECT_NE(importError().find(request + ": goal_constraints: no goal configuration"),
            std::string::npos)
      << importError();
  std::filesystem::copy_file(fixtures, dir / "scene1.yaml");
  EXPECT_NE(importError().find(" again (also "), std::string::npos) << importError();
  for (const char* f : {"scene1.yaml", "scene0001.yaml", "request0001.yaml"}) {
    std::filesystem::remove(dir / f);
  }

  // A scene without its request, and a directory with no pairs.
  std::ofstream((dir / "scene0007.yaml").string()) << "world: {collision_objects: []}\n";
  try {
    importMotionBenchMaker(dir.string(), "ur5", "gripper", "full", Pose::Identity(),
                           BaseFrame::kDh);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("scene0007.yaml: no request0007.yaml beside it"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(dir / "scene0007.yaml");
  EXPECT_THROW(importMotionBenchMaker(dir.string(), "ur5", "gripper", "full", Pose::Identity(),
                                      BaseFrame::kDh),
               DataError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace multigoal::tasks
