// Tools from a published URDF: the FT-300 sensor and Robotiq 2F-85 gripper of MotionBenchMaker's
// UR5 (tests/fixtures/published/ur5_robotiq85.urdf and its meshes, as distributed), read with
// urdfdom and assimp; their meshes' sphere covers; FCL on the meshes; the published problems
// planned with the robot they were made for.
#include "multigoal/collision/urdf_fragment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/sphere_cover.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/goalsets/joint_limits.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task.h"

namespace multigoal::collision {
namespace {

namespace fs = std::filesystem;

const std::string kUr5Dir = std::string(MULTIGOAL_ROBOTS_DIR) + "/ur5";
const std::string kUrdf = kUr5Dir + "/ur5_robotiq85.urdf";

UrdfFragmentSource robotiq() {
  UrdfFragmentSource s;
  s.urdf = kUrdf;
  s.flange = "tool0";
  s.root = "fts_robotside";
  return s;
}

// The FT-300 and the 2F-85 as a tool, with no tool centre point of its own.
Tool robotiqTool() {
  Tool tool;
  tool.name = "robotiq";
  tool.bodies = readUrdfFragment(robotiq()).bodies;
  return tool;
}

// A URDF origin, composed by hand: R = Rz(yaw) Ry(pitch) Rx(roll).
Pose origin(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "multigoal_test_urdf_fragment";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// A URDF of `tool0` and a link `t` fixed below it, `t` holding `body` (its collision elements).
std::string oneLinkUrdf(const std::string& name, const std::string& body) {
  return writeFile(name, "<robot name='r'><link name='tool0'/><link name='t'>" + body +
                             "</link><joint name='j' type='fixed'><parent link='tool0'/>"
                             "<child link='t'/></joint></robot>");
}

std::string mesh(const std::string& file) {
  return "<collision><geometry><mesh filename='" + file + "'/></geometry></collision>";
}

std::string errorOf(const UrdfFragmentSource& s) {
  try {
    readUrdfFragment(s);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfFragment, TheFilesAreThePublishedOnes) {
  EXPECT_EQ(std::string(MULTIGOAL_MESHES_SHA256),
            "5e3a9940b2ce469a610e6c52d7186544395bd8ccbf6708369c67abd0c63d355b");
  EXPECT_EQ(std::string(MULTIGOAL_URDF_SHA256),
            "eed1d28c2856f8b7c399477343da474231fac8eb43e3094253884f01dc800325");
}

// The sensor and the gripper: ten links with one mesh each, placed on the flange through the
// URDF's fixed joints. The gripper's base frame, composed here by hand from the URDF's origins
// (wrist_3 -> tool0 and wrist_3 -> ee_link -> fts_robotside -> fts_toolside ->
// robotiq_85_base_link), agrees with the reader's to 1e-12.
TEST(UrdfFragment, TheRobotiqToolIsItsTenMeshesOnTheFlange) {
  const UrdfFragment f = readUrdfFragment(robotiq());
  ASSERT_EQ(f.bodies.size(), 10u);
  for (const Body& b : f.bodies) {
    EXPECT_EQ(b.link, 6) << b.name;
    EXPECT_EQ(b.shape.type, Shape::Type::kMesh) << b.name;
    ASSERT_TRUE(b.shape.mesh) << b.name;
    EXPECT_GT(b.shape.mesh->triangles.size(), 100u) << b.name;
  }
  const Pose W3_tool0 = origin(0, 0.0823, 0, -1.570796325, 0, 0);
  const Pose W3_base = origin(0, 0.0823, 0, 0, 0, 1.570796325) *  // ee_link
                       origin(0.035, 0, 0, 0, 0, -1.57) *         // fts_robotside
                       origin(0, 0, 0.0375, 0, 0, 0) *            // fts_toolside
                       origin(0, 0, -0.037, -1.57, 0, 0);         // robotiq_85_base_link
  const Pose expected = W3_tool0.inverse() * W3_base;
  const Pose& got = f.X_F_link.at("robotiq_85_base_link");
  EXPECT_LT((got.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // The fingers reach along the flange's z: the tool's farthest point is 0.15 to 0.25 m out.
  double reach = 0.0;
  for (const Body& b : f.bodies) {
    for (const auto& v : b.shape.mesh->vertices) reach = std::max(reach, (b.X_LS * v).z());
  }
  EXPECT_GT(reach, 0.15);
  EXPECT_LT(reach, 0.25);
}

// Every point of every mesh lies in a ball of its cover (all vertices; for each triangle its
// centroid, edge midpoints and random points), and no ball reaches more than the protrusion
// past the surface (its centre within protrusion - radius of a triangle), to 1e-9 m.
TEST(UrdfFragment, EachMeshCoverHoldsItsSurfaceWithinItsProtrusion) {
  const UrdfFragment f = readUrdfFragment(robotiq());
  const double protrusion = 0.004;
  Random rng(7);
  for (const Body& b : f.bodies) {
    SCOPED_TRACE(b.name);
    const TriangleMesh& mesh = *b.shape.mesh;
    std::vector<Ball> balls = coverShape(b.shape, protrusion);
    ASSERT_FALSE(balls.empty());
    std::sort(balls.begin(), balls.end(),
              [](const Ball& p, const Ball& q) { return p.centre.x() < q.centre.x(); });
    double largest = 0.0;
    for (const Ball& ball : balls) largest = std::max(largest, ball.radius);
    auto covered = [&](const Eigen::Vector3d& p) {
      auto it = std::lower_bound(balls.begin(), balls.end(), p.x() - largest,
                                 [](const Ball& q, double x) { return q.centre.x() < x; });
      for (; it != balls.end() && it->centre.x() <= p.x() + largest; ++it) {
        if ((it->centre - p).norm() <= it->radius + 1e-9) return true;
      }
      return false;
    };
    int missed = 0;
    for (const auto& v : mesh.vertices) missed += covered(v) ? 0 : 1;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[1])];
      const Eigen::Vector3d& e = mesh.vertices[static_cast<std::size_t>(t[2])];
      double u = rng.uniform(), w = rng.uniform();
      if (u + w > 1.0) u = 1.0 - u, w = 1.0 - w;
      for (const Eigen::Vector3d& p :
           {Eigen::Vector3d((a + c + e) / 3.0), Eigen::Vector3d(0.5 * (a + c)),
            Eigen::Vector3d(0.5 * (c + e)), Eigen::Vector3d(0.5 * (e + a)),
            Eigen::Vector3d(a + u * (c - a) + w * (e - a))}) {
        missed += covered(p) ? 0 : 1;
      }
    }
    EXPECT_EQ(missed, 0);
    // Tightness, on a sample of balls (each test is linear in the triangles).
    for (std::size_t i = 0; i < balls.size(); i += std::max<std::size_t>(1, balls.size() / 40)) {
      EXPECT_LE(balls[i].radius + mesh.distance(balls[i].centre), protrusion + 1e-9);
    }
    RecordProperty(b.name + "_balls", static_cast<int>(balls.size()));
  }
}

// FCL checks the meshes themselves: a small box placed at a point of the gripper's surface is
// a contact of that body, and moved 2 cm beyond the tool's reach it is none (the world with no
// padding, as the referee's is).
TEST(UrdfFragment, FclChecksTheMeshes) {
  const RobotGeometry geometry = withTool(robotGeometry("ur5"), robotiqTool());
  const kinematics::UrModel model = kinematics::urModel("ur5");
  kinematics::Configuration q;
  q << 0.3, -1.2, 1.4, -1.8, -1.5, 0.2;
  const kinematics::LinkFrames frames = kinematics::forwardKinematics(model, q);
  const int b = geometry.find("robotiq_85_base_link");
  ASSERT_GE(b, 0);
  const Body& body = geometry.bodies[static_cast<std::size_t>(b)];
  const Eigen::Vector3d p_W = frames[6] * body.X_LS * body.shape.mesh->vertices.front();
  Scene scene;
  SceneObject box{"probe", Shape::box(0.004, 0.004, 0.004), Pose::Identity()};
  box.X_WS.translation() = p_W;
  scene.objects.push_back(box);
  const goalsets::JointLimits limits = goalsets::jointLimitProfile("full");
  CollisionWorld touching(model, geometry, scene, limits);
  touching.setPadding(0.0);
  touching.setChecker(CollisionWorld::Checker::kFcl);
  const ValidityReport r = touching.check(q, true);
  EXPECT_FALSE(r.valid);
  bool named = false;
  for (const auto& c : r.contacts) named = named || (c.body == body.name && c.other == "probe");
  EXPECT_TRUE(named) << r.describe();
  scene.objects[0].X_WS.translation() = frames[6] * Eigen::Vector3d(0.0, 0.0, 0.27);
  CollisionWorld apart(model, geometry, scene, limits);
  apart.setPadding(0.0);
  apart.setChecker(CollisionWorld::Checker::kFcl);
  EXPECT_TRUE(apart.check(q, true).valid) << apart.check(q, true).describe();
}

// A configuration free by FCL with an object just past a mesh, within the reach of its sphere
// cover: the planner's checker refuses it, and refusal() and startProblem() say why, not
// "invalid" alone; 5 cm away it is free to both.
TEST(UrdfFragment, AStartWithinTheMeshCoverIsRefusedWithItsReason) {
  const Tool tool = robotiqTool();
  const RobotGeometry geometry = withTool(robotGeometry("ur5"), tool);
  const kinematics::UrModel model = kinematics::urModel("ur5");
  kinematics::Configuration q;
  q << 0.3, -1.2, 1.4, -1.8, -1.5, 0.2;
  const Pose X_WF = kinematics::forwardKinematics(model, q)[6];
  // The tool's farthest vertex along the flange's z: nothing of it lies beyond.
  Eigen::Vector3d tip(0.0, 0.0, -1.0);
  for (const Body& b : tool.bodies) {
    for (const Eigen::Vector3d& v : b.shape.mesh->vertices) {
      if ((b.X_LS * v).z() > tip.z()) tip = b.X_LS * v;
    }
  }
  const goalsets::JointLimits limits = goalsets::jointLimitProfile("full");
  const auto world = [&](double beyond) {
    Scene scene;
    SceneObject probe{"probe", Shape::sphere(0.001), Pose::Identity()};
    probe.X_WS.translation() = X_WF * (tip + Eigen::Vector3d(0.0, 0.0, beyond + 0.001));
    scene.objects.push_back(probe);
    CollisionWorld w(model, geometry, scene, limits);
    w.setPadding(0.0);
    w.setChecker(CollisionWorld::Checker::kSpheres);
    return w;
  };
  // 0.3 mm past the farthest vertex (the cover's balls reach less past a corner than the 1 cm
  // they may elsewhere; at 1 mm this corner is already clear of them).
  const CollisionWorld near = world(0.0003);
  EXPECT_TRUE(near.check(q).valid);  // FCL: 0.3 mm clear
  EXPECT_FALSE(near.isValid(q));     // the planner's checker: within the cover
  const std::string why = startProblem(near, q);
  EXPECT_EQ(why.rfind("start configuration is invalid: free by FCL, but a mesh's sphere cover", 0),
            0u)
      << why;
  EXPECT_NE(why.find("0.01 m"), std::string::npos) << why;
  const CollisionWorld far = world(0.05);
  EXPECT_TRUE(far.isValid(q));
  EXPECT_EQ(refusal(far, q), "");
}

// The sphere checker never calls a configuration free that FCL finds in contact: random
// configurations near a wall of boxes, the tool's meshes in the model.
TEST(UrdfFragment, TheSphereCheckerIsSoundOnTheMeshes) {
  const Tool tool = robotiqTool();
  const RobotGeometry geometry = withTool(robotGeometry("ur5"), tool);
  const kinematics::UrModel model = kinematics::urModel("ur5");
  Scene scene;
  Random rng(11);
  for (int i = 0; i < 12; ++i) {
    SceneObject o{"box" + std::to_string(i), Shape::box(0.1, 0.1, 0.1), Pose::Identity()};
    // Around the arm, clear of its base.
    const double angle = rng.uniform(-M_PI, M_PI), distance = rng.uniform(0.35, 0.7);
    o.X_WS.translation() = Eigen::Vector3d(distance * std::cos(angle), distance * std::sin(angle),
                                           rng.uniform(-0.2, 0.8));
    scene.objects.push_back(o);
  }
  const goalsets::JointLimits limits = goalsets::jointLimitProfile("full");
  CollisionWorld spheres(model, geometry, scene, limits);
  spheres.setChecker(CollisionWorld::Checker::kSpheres);
  CollisionWorld exact(model, geometry, scene, limits);
  exact.setChecker(CollisionWorld::Checker::kFcl);
  int free = 0, unsound = 0;
  for (int k = 0; k < 300; ++k) {
    kinematics::Configuration q;
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-M_PI, M_PI);
    const bool says_free = spheres.isValid(q);
    free += says_free ? 1 : 0;
    if (says_free && !exact.isValid(q)) ++unsound;
  }
  EXPECT_EQ(unsound, 0);
  EXPECT_GT(free, 30);  // the test has free configurations to judge
}

TEST(UrdfFragment, BadInputSaysWhatAndWhere) {
  UrdfFragmentSource s = robotiq();
  s.urdf = kUr5Dir + "/nosuch.urdf";
  EXPECT_NE(errorOf(s).find("nosuch.urdf: no such file"), std::string::npos) << errorOf(s);
  s = robotiq();
  s.urdf = writeFile("broken.urdf", "<robot name='r'><link name='a'></robot>");
  EXPECT_NE(errorOf(s).find("not a URDF urdfdom can read"), std::string::npos) << errorOf(s);
  s = robotiq();
  s.root = "gripper";
  EXPECT_NE(errorOf(s).find("root link 'gripper': no such link"), std::string::npos) << errorOf(s);
  s = robotiq();
  s.root = "upper_arm_link";  // the arm's joints lie between it and the flange
  EXPECT_NE(errorOf(s).find("joint 'wrist_3_joint' between flange 'tool0' and root "
                            "'upper_arm_link' moves"),
            std::string::npos)
      << errorOf(s);
  s = robotiq();
  s.joints["robotiq_85_left_knuckle_joint"] = 0.3;  // fixed in this URDF
  EXPECT_NE(errorOf(s).find("joint 'robotiq_85_left_knuckle_joint' is fixed"), std::string::npos)
      << errorOf(s);
  s = robotiq();
  s.joints["no_joint"] = 0.3;
  EXPECT_NE(errorOf(s).find("joint 'no_joint': no such joint"), std::string::npos) << errorOf(s);
  s = robotiq();
  s.urdf = oneLinkUrdf("missing_mesh.urdf", mesh("meshes/nosuch.stl"));
  s.root = "t";
  EXPECT_NE(errorOf(s).find("link 't': mesh "), std::string::npos) << errorOf(s);
  EXPECT_NE(errorOf(s).find("nosuch.stl: no such mesh file"), std::string::npos) << errorOf(s);
  s.urdf = oneLinkUrdf("escaping.urdf", mesh("package://meshes/../../../etc/passwd.stl"));
  EXPECT_NE(errorOf(s).find("leaves the package directory"), std::string::npos) << errorOf(s);
  s.urdf = oneLinkUrdf("other_format.urdf", mesh("part.3ds"));
  writeFile("part.3ds", "not a mesh");
  EXPECT_NE(errorOf(s).find("not a mesh format read here"), std::string::npos) << errorOf(s);
  s.urdf = oneLinkUrdf("huge_box.urdf",
                       "<collision><geometry><box size='1e300 1 1'/></geometry></collision>");
  EXPECT_NE(errorOf(s).find("link 't': box size must be positive and at most 1000 m"),
            std::string::npos)
      << errorOf(s);
  s.urdf = oneLinkUrdf("far_origin.urdf",
                       "<collision><origin xyz='1e9 0 0'/><geometry><box size='1 1 1'/>"
                       "</geometry></collision>");
  EXPECT_NE(errorOf(s).find("link 't' collision: origin not finite, beyond 1000 m"),
            std::string::npos)
      << errorOf(s);
  s.urdf = oneLinkUrdf("no_geometry.urdf", "");
  EXPECT_NE(errorOf(s).find("have no collision geometry"), std::string::npos) << errorOf(s);
}

// A gripper's moving joints stand where they are told, mimic joints following: a finger on a
// revolute joint about x, 0.05 m out, turned by 0.4 rad, and its twin turned by -2 x 0.4 + 0.1.
TEST(UrdfFragment, FingersStandAtTheOpeningGiven) {
  UrdfFragmentSource s;
  s.flange = "tool0";
  s.root = "palm";
  s.urdf = writeFile(
      "fingers.urdf",
      "<robot name='g'><link name='tool0'/><link name='palm'/>"
      "<link name='left'><collision><origin xyz='0 0 0.02'/><geometry><box size='0.01 0.01 0.04'/>"
      "</geometry></collision></link>"
      "<link name='right'><collision><origin xyz='0 0 0.02'/><geometry><box size='0.01 0.01 0.04'/>"
      "</geometry></collision></link>"
      "<joint name='mount' type='fixed'><parent link='tool0'/><child link='palm'/></joint>"
      "<joint name='finger' type='revolute'><parent link='palm'/><child link='left'/>"
      "<origin xyz='0 0.05 0'/><axis xyz='1 0 0'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
      "<joint name='twin' type='revolute'><parent link='palm'/><child link='right'/>"
      "<origin xyz='0 -0.05 0'/><axis xyz='1 0 0'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/>"
      "<mimic joint='finger' multiplier='-2' offset='0.1'/></joint></robot>");
  s.joints["finger"] = 0.4;
  const UrdfFragment f = readUrdfFragment(s);
  ASSERT_EQ(f.bodies.size(), 2u);
  auto expected = [](double y, double angle) {
    Pose X = Pose::Identity();
    X.translation() = Eigen::Vector3d(0.0, y, 0.0);
    X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
    Pose up = Pose::Identity();
    up.translation() = Eigen::Vector3d(0.0, 0.0, 0.02);
    return X * up;
  };
  EXPECT_LT((f.bodies[0].X_LS.matrix() - expected(0.05, 0.4).matrix()).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_LT((f.bodies[1].X_LS.matrix() - expected(-0.05, -0.7).matrix()).cwiseAbs().maxCoeff(),
            1e-12);
  s.joints["finger"] = 1.5;  // beyond its upper limit
  EXPECT_NE(errorOf(s).find("joint 'finger': position 1.5"), std::string::npos) << errorOf(s);
  s.joints["finger"] = 0.6;  // the twin at -1.1: beyond its lower limit
  EXPECT_NE(errorOf(s).find("joint 'twin': position -1.1"), std::string::npos) << errorOf(s);
  s.joints.erase("finger");
  s.joints["twin"] = 0.2;
  EXPECT_NE(errorOf(s).find("joint 'twin' mimics 'finger': give that joint's position"),
            std::string::npos)
      << errorOf(s);
}

// A tool file naming the URDF: the TCP given in a link's frame, files relative to the tool file.
TEST(UrdfFragment, AToolFileNamesItsUrdf) {
  const std::string path = kUr5Dir + "/robotiq_2f85.test.yaml";
  std::ofstream(path)
      << "name: robotiq_2f85\n"
         "urdf: {file: ur5_robotiq85.urdf, root: fts_robotside}\n"
         "tool_centre_point: {link: robotiq_85_base_link, position: [0, 0, 0.15]}\n";
  const Tool t = tool(path);
  EXPECT_EQ(t.bodies.size(), 10u);
  const UrdfFragment f = readUrdfFragment(robotiq());
  const Eigen::Vector3d expected =
      f.X_F_link.at("robotiq_85_base_link") * Eigen::Vector3d(0.0, 0.0, 0.15);
  EXPECT_LT((t.X_FT.translation() - expected).norm(), 1e-12);
  std::ofstream(path) << "name: robotiq_2f85\n"
                         "urdf: {file: ur5_robotiq85.urdf, root: fts_robotside}\n"
                         "tool_centre_point: {link: palm, position: [0, 0, 0.15]}\n";
  try {
    tool(path);
    ADD_FAILURE() << "an unknown TCP link was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("robotiq_2f85.test.yaml:3: tool_centre_point.link: "
                                         "'palm' is not a link of the tool's URDF fragment"),
              std::string::npos)
        << e.what();
  }
}

// MotionBenchMaker's problems with the robot they were made for: problem 1 of each scenario
// imported unedited with the Robotiq tool, planned with the 32 closest goals on an iteration
// budget, the path passed by the referee (FCL on the meshes themselves).
TEST(UrdfFragment, PublishedProblemsPlanWithTheRobotiqTool) {
  const std::string path = kUr5Dir + "/robotiq_2f85.plan.yaml";
  std::ofstream(path)
      << "name: robotiq_2f85\n"
         "urdf: {file: ur5_robotiq85.urdf, root: fts_robotside}\n"
         "tool_centre_point: {link: robotiq_85_base_link, position: [0, 0, 0.15]}\n";
  Pose X_WB = Pose::Identity();
  X_WB.linear() = Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.9144);
  for (const char* scenario : {"box_ur5", "cage_ur5"}) {
    SCOPED_TRACE(scenario);
    const tasks::Task t = tasks::importMotionBenchMaker(
        std::string(MULTIGOAL_PUBLISHED_DIR) + "/problems/" + scenario, "ur5", path, "full", X_WB,
        tasks::BaseFrame::kBaseLink);
    const tasks::TaskContext context = tasks::loadContext(t);
    ASSERT_EQ(context.geometry.bodies.size(), robotGeometry("ur5").bodies.size() + 10);
    planners::GoalChoice choice;
    const planners::PreparedQuery query =
        planners::prepareQuery(t, context, 0, choice, CollisionWorld::Checker::kSpheres);
    const planners::PlanResult r = planners::plan(query, planners::plannerId("RRTConnect*+S"),
                                                  planners::Budget::ofIterations(5000));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(r.path.front(), t.queries[0].start);
    EXPECT_EQ(r.referee_rejections, 0);
  }
}

}  // namespace
}  // namespace multigoal::collision
