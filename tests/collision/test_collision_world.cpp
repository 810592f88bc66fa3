#include "multigoal/collision/collision_world.h"

#include <gtest/gtest.h>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/goalsets/joint_limits.h"
#include "multigoal/kinematics/forward_kinematics.h"

namespace multigoal::collision {
namespace {

using kinematics::Configuration;

Configuration config(double a, double b, double c, double d, double e, double f) {
  Configuration q;
  q << a, b, c, d, e, f;
  return q;
}

// A robot whose only body is a capsule on the flange: radius 0.05, axis along the flange's z
// from 0 to 0.1. Boxes are placed against it along the flange's x axis.
class CapsuleAgainstBox : public ::testing::Test {
 protected:
  CapsuleAgainstBox()
      : model_(kinematics::urModel("ur5")), q_(config(0.3, -1.2, 1.4, -0.5, 1.1, 0.2)) {
    Body body;
    body.name = "probe";
    body.link = 6;
    body.shape = Shape::capsule(0.05, 0.1);
    body.X_LS.translation() << 0, 0, 0.05;
    geometry_.robot = "probe";
    geometry_.bodies.push_back(body);
  }

  // A 0.2 m box whose face is `gap` metres from the capsule's surface, beside its middle.
  CollisionWorld worldWithGap(double gap) const {
    const Pose X_WF = kinematics::flangePose(model_, q_);
    SceneObject box;
    box.id = "box";
    box.shape = Shape::box(0.2, 0.2, 0.2);
    box.X_WS = X_WF;
    box.X_WS.translation() = X_WF * Eigen::Vector3d(0.05 + gap + 0.1, 0, 0.05);
    Scene scene;
    scene.objects.push_back(box);
    CollisionWorld world(model_, geometry_, scene, goalsets::jointLimitProfile("full"));
    world.setPadding(padding);
    return world;
  }
  double padding = 0.0;  // the named cases are about the bodies as they are

  kinematics::UrModel model_;
  Configuration q_;
  RobotGeometry geometry_;
};

TEST_F(CapsuleAgainstBox, NamedCases) {
  struct Case {
    const char* name;
    double gap;
    bool valid;
    double distance;  // expected signed distance
  };
  const Case cases[] = {
      {"clear by 1 cm", 0.01, true, 0.01},
      {"just clear (0.5 mm)", 0.0005, true, 0.0005},
      {"just touching (0.5 mm overlap)", -0.0005, false, -0.0005},
      {"deep (2 cm overlap)", -0.02, false, -0.02},
  };
  for (const auto& c : cases) {
    const CollisionWorld world = worldWithGap(c.gap);
    const ValidityReport report = world.check(q_);
    EXPECT_EQ(report.valid, c.valid) << c.name << ": " << report.describe();
    const auto distances = world.bodyDistances(q_);
    ASSERT_EQ(distances.size(), 1u);
    EXPECT_NEAR(distances[0].distance, c.distance, 1e-4) << c.name;  // GJK/EPA tolerance
    // The normal points from the box towards the capsule: along -x of the flange.
    const Eigen::Vector3d away = -kinematics::flangePose(model_, q_).linear().col(0);
    EXPECT_GT(distances[0].normal_W.dot(away), 0.99) << c.name;
    if (!c.valid) {
      ASSERT_EQ(report.contacts.size(), 1u);
      EXPECT_EQ(report.contacts[0].body, "probe");
      EXPECT_EQ(report.contacts[0].other, "box");
    }
  }
}

TEST_F(CapsuleAgainstBox, PaddingGrowsTheBodiesButNotTheReportedDistance) {
  padding = 0.005;
  const CollisionWorld clear_by_3mm = worldWithGap(0.003);
  EXPECT_FALSE(clear_by_3mm.isValid(q_)) << "within the 5 mm padding";
  EXPECT_NEAR(clear_by_3mm.bodyDistances(q_)[0].distance, 0.003, 1e-4);
  EXPECT_TRUE(worldWithGap(0.006).isValid(q_));
  EXPECT_DOUBLE_EQ(clear_by_3mm.padding(), 0.005);
}

// Padding grows a body in every direction: a cylinder's flat end too (a disc 3 mm from a box
// face is within the padding), but not a body that never moves (the base), with either checker.
TEST(Padding, GrowsCylinderEndsAndLeavesStaticBodiesAlone) {
  const kinematics::UrModel model = kinematics::urModel("ur5");
  const Configuration q = config(0.3, -1.2, 1.4, -0.5, 1.1, 0.2);
  RobotGeometry geometry;
  geometry.robot = "probe";
  Body disc{"disc", 6, Shape::cylinder(0.045, 0.003), Pose::Identity()};
  Body base{"base", 0, Shape::cylinder(0.075, 0.07), Pose::Identity()};
  base.X_LS.translation() << 0, 0, 0.035;
  geometry.bodies = {base, disc};
  const Pose X_WF = kinematics::flangePose(model, q);
  for (auto checker : {CollisionWorld::Checker::kFcl, CollisionWorld::Checker::kSpheres}) {
    for (double gap : {0.003, 0.006}) {
      Scene scene;
      // A box beyond the disc's face (along the flange's z), and a pedestal 1 mm below the base.
      SceneObject face{"face", Shape::box(0.2, 0.2, 0.2), X_WF};
      face.X_WS.translation() = X_WF * Eigen::Vector3d(0, 0, 0.0015 + gap + 0.1);
      SceneObject pedestal{"pedestal", Shape::box(0.3, 0.3, 0.6), Pose::Identity()};
      pedestal.X_WS.translation() << 0, 0, -0.301;
      scene.objects = {face, pedestal};
      CollisionWorld world(model, geometry, scene, goalsets::jointLimitProfile("full"));
      world.setChecker(checker);
      EXPECT_EQ(world.isValid(q), gap > 0.005) << "gap " << gap;
      if (gap < 0.005) {
        const ValidityReport r = world.check(q);
        ASSERT_EQ(r.contacts.size(), 1u) << r.describe();
        EXPECT_EQ(r.contacts[0].body, "disc");
        EXPECT_EQ(r.contacts[0].other, "face");
      }
    }
  }
}

TEST_F(CapsuleAgainstBox, InsideTheBoxAndAllowedContacts) {
  const Pose X_WF = kinematics::flangePose(model_, q_);
  SceneObject box;
  box.id = "crate";
  box.shape = Shape::box(0.5, 0.5, 0.5);
  box.X_WS = X_WF;  // the capsule sits wholly inside
  Scene scene;
  scene.objects.push_back(box);
  CollisionWorld world(model_, geometry_, scene, goalsets::jointLimitProfile("full"));
  EXPECT_FALSE(world.isValid(q_));
  const auto d = world.bodyDistances(q_);
  EXPECT_LT(d[0].distance, -0.1) << "penetration depth of a body 0.2 m inside";
  world.setAllowedContacts({{"probe", "crate"}});
  EXPECT_TRUE(world.isValid(q_));
  EXPECT_THROW(world.setAllowedContacts({{"probe", "nothing"}}), InvalidArgument);
}

// Every UR model: the elbow at +-pi folds the forearm onto the upper arm, whatever the other
// joints, and the zero and upright (home) poses are free.
TEST(SelfCollision, ElbowAtPlusMinusPiForAnyOtherJointsOnEveryUrModel) {
  for (const std::string& name : kinematics::knownUrModels()) {
    const CollisionWorld world(kinematics::urModel(name), robotGeometry(name), Scene{},
                               goalsets::jointLimitProfile("full"));
    Random rng(77);
    for (int trial = 0; trial < 1000; ++trial) {
      Configuration q;
      for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-2 * M_PI, 2 * M_PI);
      q[2] = trial % 2 == 0 ? M_PI : -M_PI;
      const ValidityReport report = world.check(q);
      ASSERT_FALSE(report.valid) << name << ": elbow at +-pi must self-collide: " << q.transpose();
      ASSERT_FALSE(report.contacts.empty());
      EXPECT_TRUE(report.contacts[0].self);
    }
    EXPECT_TRUE(world.isValid(Configuration::Zero())) << name;
    EXPECT_TRUE(world.isValid(config(0, -1.5708, 1.5708, -1.5708, -1.5708, 0))) << name;
  }
}

TEST(JointLimits, OutsideTheProfileIsInvalid) {
  const auto ur5 = kinematics::urModel("ur5");
  const CollisionWorld world(ur5, robotGeometry("ur5"), Scene{},
                             goalsets::jointLimitProfile("vine"));
  const ValidityReport report = world.check(config(0, 0.5, 1.0, -1.5, -1.5, 0));
  EXPECT_FALSE(report.valid);
  EXPECT_EQ(report.joint_outside_limits, 1);
  EXPECT_EQ(report.describe().rfind("joint 2 outside limits", 0), 0u) << report.describe();
}

// The cubicle task's shelf, read from the committed task file.
Scene shelfScene() {
  const YamlFile file(std::string(MULTIGOAL_TEST_DATA_DIR) + "/tasks/cubicle.yaml");
  return readScene(file, file.root()["scenes"][0], "scenes[0].");
}

class CubicleWorld : public ::testing::Test {
 protected:
  CubicleWorld()
      : world_(kinematics::urModel("ur5"), withTool(robotGeometry("ur5"), tool("gripper")),
               shelfScene(), goalsets::jointLimitProfile("cubicle")) {}

  Configuration randomValid(Random& rng) const {
    while (true) {
      Configuration q;
      for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
      if (world_.isValid(q)) return q;
    }
  }

  CollisionWorld world_;
};

TEST_F(CubicleWorld, DistanceGradientsAgreeWithFiniteDifferences) {
  Random rng(3);
  const double h = 1e-4;
  int compared = 0;
  int close = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Configuration q = randomValid(rng);
    const auto distances = world_.bodyDistances(q);
    for (const auto& d : distances) {
      if (d.object < 0 || d.distance > 0.3) continue;
      for (int j = 0; j < 6; ++j) {
        Configuration qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const double numeric =
            (world_.bodyDistances(qp)[static_cast<std::size_t>(d.body)].distance -
             world_.bodyDistances(qm)[static_cast<std::size_t>(d.body)].distance) /
            (2 * h);
        // FCL's GJK/EPA answers to about 1e-6 m, which central differences with a 1e-4 rad
        // step turn into up to ~1e-2 of noise; nearly all agree far better than that.
        EXPECT_NEAR(d.gradient[j], numeric, 5e-3) << "body " << d.body << " joint " << j;
        close += std::abs(d.gradient[j] - numeric) < 1e-3 ? 1 : 0;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GE(close, compared * 95 / 100) << close << " of " << compared << " within 1e-3";
}

TEST_F(CubicleWorld, SelfDistanceGradientsAgreeWithFiniteDifferences) {
  Random rng(12);
  const double h = 1e-4;
  int compared = 0, close = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Configuration q;
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
    for (const auto& p : world_.selfDistances(q, 0.05)) {
      Configuration numeric;
      for (int j = 0; j < 6; ++j) {
        Configuration a = q, b = q;
        a[j] += h;
        b[j] -= h;
        double da = 0.0, db = 0.0;
        for (const auto& x : world_.selfDistances(a, 1.0)) {
          if (x.body_a == p.body_a && x.body_b == p.body_b) da = x.distance;
        }
        for (const auto& x : world_.selfDistances(b, 1.0)) {
          if (x.body_a == p.body_a && x.body_b == p.body_b) db = x.distance;
        }
        numeric[j] = (da - db) / (2 * h);
      }
      ++compared;
      close += (numeric - p.gradient).norm() < 1e-2 * std::max(1.0, numeric.norm()) ? 1 : 0;
    }
  }
  ASSERT_GT(compared, 100);
  // FCL's GJK answers cylinder and box distances to a few 1e-6 m: most, not all, agree to 1e-2.
  EXPECT_GE(close, compared * 9 / 10) << close << " of " << compared;
}

TEST_F(CubicleWorld, MotionChecksStepAtMostTheResolution) {
  Random rng(8);
  const auto& geometry = world_.geometry();
  for (int trial = 0; trial < 50; ++trial) {
    const Configuration a = randomValid(rng), b = randomValid(rng);
    const int steps = world_.motionSteps(a, b);
    Configuration previous = a;
    double worst = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const Configuration q = a + (b - a) * (static_cast<double>(k) / steps);
      const auto fa = kinematics::forwardKinematics(world_.model(), previous);
      const auto fb = kinematics::forwardKinematics(world_.model(), q);
      for (const auto& body : geometry.bodies) {
        // The body's farthest points: its centre pushed out by its bounding radius.
        for (const Eigen::Vector3d& offset :
             {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
              Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, -1)}) {
          const Eigen::Vector3d local = body.X_LS * (body.shape.boundingRadius() * offset);
          const auto link = static_cast<std::size_t>(body.link);
          worst = std::max(worst, (fb[link] * local - fa[link] * local).norm());
        }
      }
      previous = q;
    }
    EXPECT_LE(worst, world_.motionResolution() + 1e-12);
  }
}

TEST_F(CubicleWorld, MotionThroughTheShelfIsInvalid) {
  Random rng(21);
  int found = 0;
  for (int trial = 0; trial < 200 && found < 5; ++trial) {
    const Configuration a = randomValid(rng), b = randomValid(rng);
    if (world_.isValid(0.5 * (a + b))) continue;
    EXPECT_FALSE(world_.isMotionValid(a, b));
    ++found;
  }
  EXPECT_EQ(found, 5);
  // A tiny motion from a valid configuration stays valid.
  const Configuration a = randomValid(rng);
  Configuration b = a;
  b[5] += 1e-3;
  EXPECT_TRUE(world_.isMotionValid(a, b));
}

// Issue 32, item 7: a robot standing on a table. The base never moves, so its contact with a
// static object is the scene's property, found once (within 1e-6 m: faces laid on each other
// touch however rounding falls) and allowed by the user, not a per-configuration verdict: the
// same table top at z = 0 centred under the base or 0.3 m away touches; 0.1 mm lower it does
// not. Both checkers agree, and a contact left makes every configuration invalid, naming it.
TEST(StaticContacts, ABaseOnATableIsTheScenesPropertyNotRounding) {
  const kinematics::UrModel model = kinematics::urModel("ur5");
  const RobotGeometry geometry = robotGeometry("ur5");
  const Configuration q = config(0.3, -1.2, 1.4, -0.5, 1.1, 0.2);
  auto world = [&](double x, double top, CollisionWorld::Checker checker) {
    SceneObject table;
    table.id = "table";
    table.shape = Shape::box(1.0, 1.0, 0.02);
    table.X_WS.translation() << x, 0.0, top - 0.01;
    Scene scene;
    scene.objects.push_back(table);
    CollisionWorld w(model, geometry, scene, goalsets::jointLimitProfile("full"));
    w.setChecker(checker);
    return w;
  };
  for (const auto checker : {CollisionWorld::Checker::kFcl, CollisionWorld::Checker::kSpheres}) {
    for (const double x : {0.0, 0.3, 0.123456789}) {
      CollisionWorld on = world(x, 0.0, checker);
      ASSERT_EQ(on.staticContacts().size(), 1u) << x;
      EXPECT_EQ(on.staticContacts()[0].body, "base");
      EXPECT_EQ(on.staticContacts()[0].other, "table");
      EXPECT_FALSE(on.isValid(q));
      EXPECT_EQ(on.check(q).describe(), "base - table");
      on.setAllowedContacts({{"base", "table"}});
      EXPECT_TRUE(on.staticContacts().empty());
      EXPECT_TRUE(on.isValid(q)) << on.check(q).describe();
      const CollisionWorld below = world(x, -1e-4, checker);
      EXPECT_TRUE(below.staticContacts().empty());
      EXPECT_TRUE(below.isValid(q));
    }
  }
}

}  // namespace
}  // namespace multigoal::collision
