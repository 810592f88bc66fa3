// Loading robot and tool bodies: a node of the wrong kind is a file:line error. The first case
// is the crash the tool fuzzer found (fuzz/corpus/tool/crash_scalar_tcp.yaml): a scalar where
// a map was expected made yaml-cpp throw past every handler (exit 4, or abort in the fuzzer).
#include "multigoal/collision/robot_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "scratch_dir.h"

namespace multigoal::collision {
namespace {

std::string write(const std::string& name, const std::string& content) {
  const auto path = multigoal::tests::scratchDir() / ("geometry_" + name);
  std::ofstream(path) << content;
  return path.string();
}

std::string errorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LoadTool, AScalarWhereAMapBelongsIsAFileLineError) {
  const std::string tool =
      write("scalar_tcp.yaml",
            "name: t\nbodies:\n  - {name: palm, shape: box, size: [0.1, 0.1, 0.1]}\n"
            "tool_centre_point: 15\n");
  EXPECT_EQ(errorOf([&] { loadTool(tool); }),
            tool + ":4: tool_centre_point: expected a map with position and orientation");
  const std::string fuzzed =
      std::string(MULTIGOAL_SOURCE_DIR) + "/fuzz/corpus/tool/crash_scalar_tcp.yaml";
  EXPECT_EQ(errorOf([&] { loadTool(fuzzed); }).rfind(fuzzed + ":9: ", 0), 0u);
}

TEST(LoadRobotGeometry, AScalarWhereAMapBelongsIsAFileLineError) {
  const std::string robot = write("scalar_body.yaml", "robot: ur5\nbodies:\n  - 7\n");
  const std::string message = errorOf([&] { loadRobotGeometry(robot); });
  EXPECT_EQ(message.rfind(robot + ":3: ", 0), 0u) << message;
}

// A link index is read as a number: one beyond int's range (the robot_geometry fuzzer's
// fuzz/corpus/robot_geometry/crash_link_overflow.yaml) was converted to int before its range
// was checked, undefined behaviour that UBSan stopped on. Every bad index is one error.
TEST(LoadRobotGeometry, ALinkIndexOutsideZeroToSixIsAFileLineError) {
  for (const char* link : {"2e87", "7", "-1", "2.5", "-1e300"}) {
    const std::string robot =
        write("bad_link.yaml", std::string("robot: ur5\nbodies:\n  - {name: base, link: ") + link +
                                   ", shape: sphere, radius: 0.1}\n");
    EXPECT_EQ(errorOf([&] { loadRobotGeometry(robot); }),
              robot + ":3: body 'base'.link: must be an integer in 0..6")
        << link;
  }
  const std::string fuzzed =
      std::string(MULTIGOAL_SOURCE_DIR) + "/fuzz/corpus/robot_geometry/crash_link_overflow.yaml";
  EXPECT_NE(errorOf([&] { loadRobotGeometry(fuzzed); }), "no error");
}

// The bodies of every UR model but the UR5 cover each link's published envelope: a tube of the
// published radius about the kinematic skeleton (the base axis up to the shoulder, the shoulder
// axis out to the upper arm's plane, the upper arm, the elbow axis back to the forearm's plane,
// the forearm, the three wrist axes and the flange), each housing's axis segment stretched to
// the housing's published extent along it. Within a radius of a joint with the next segment
// the tube narrows to the joint's centre (there the perpendicular neighbour's tube is the
// envelope, checked as its own segment). The skeleton comes from forward kinematics and the
// offsets and extents below, not from the bodies' own from/to, so a body missing, cut short, in
// the wrong frame, plane or direction, or thinner than published leaves envelope points
// uncovered. Radii, offsets and extents: google-deepmind/mujoco_menagerie
// universal_robots_MODEL/MODEL.xml, the collision capsule of each housing and tube (the sources
// the data files cite).
struct PublishedEnvelope {
  const char* robot;
  double shoulder_plane;  ///< the upper arm's plane along the shoulder axis (m)
  double forearm_plane;   ///< the forearm's plane along the elbow axis (m)
  /// base axis (pan), shoulder, upper arm, elbow, forearm, wrists 1-3, flange (m)
  std::array<double, 9> radius;
  /// Each housing's extent along its axis (pan, shoulder, elbow, wrists 1-3): relative to d1,
  /// the shoulder plane, the forearm plane (elbow, wrist 1), or its frame's origin (wrists 2-3).
  std::array<std::pair<double, double>, 6> extent;
  double flange_from;  ///< where the flange cylinder begins along z5 (it ends at d6)
};

const PublishedEnvelope kEnvelopes[] = {
    {"ur3",
     0.1198,
     0.0275,
     {0.0456, 0.0458, 0.0458, 0.0388, 0.0318, 0.0324, 0.0323, 0.0323, 0.0372},
     {{{-0.02025, 0.03395},
       {-0.1424, 0.0338},
       {-0.0081, 0.1301},
       {-0.03, 0.1006},
       {-0.0301, 0.1015},
       {-0.02984, 0.02636}}},
     0.0406},
    {"ur3e",
     0.12,
     0.027,
     {0.047, 0.0471, 0.0454, 0.0394, 0.0313, 0.0325, 0.0323, 0.0323, 0.0376},
     {{{-0.0101, 0.0343},
       {-0.143, 0.034},
       {-0.0055, 0.1297},
       {-0.0302, 0.1198},
       {-0.0307, 0.1009},
       {-0.03018, 0.03422}}},
     0.0504},
    {"ur5e",
     0.138,
     0.007,
     {0.06, 0.06, 0.05, 0.055, 0.038, 0.04, 0.04, 0.04, 0.04},
     {{{-0.1, 0.02}, {-0.1, 0.02}, {0.02, 0.14}, {-0.02, 0.12}, {-0.02, 0.1}, {-0.02, 0.06}}},
     0.06},
    {"ur10",
     0.176,
     0.049042,
     {0.0759, 0.0762, 0.0541, 0.0615, 0.0438, 0.0467, 0.0457, 0.0456, 0.0453},
     {{{-0.0131, 0.0499},
       {-0.2131, 0.0489},
       {-0.0366, 0.1634},
       {-0.034, 0.137},
       {-0.0335, 0.1387},
       {-0.03419, 0.03881}}},
     0.0616},
    {"ur10e",
     0.176,
     0.039,
     {0.078, 0.078, 0.06, 0.058, 0.043, 0.05, 0.046, 0.046, 0.046},
     {{{-0.07, 0.03},
       {-0.13, 0.03},
       {0.015, 0.145},
       {-0.01, 0.13},
       {-0.015, 0.115},
       {-0.015, 0.071}}},
     0.077},
    {"ur16e",
     0.1762,
     0.0393,
     {0.0764, 0.0765, 0.0553, 0.0604, 0.0465, 0.0478, 0.0469, 0.0474, 0.0514},
     {{{-0.0053, 0.0553},
       {-0.2138, 0.0542},
       {-0.0239, 0.1781},
       {-0.0331, 0.1577},
       {-0.0336, 0.1424},
       {-0.03301, 0.04419}}},
     0.0677},
};

// A piece of the envelope: the tube of `radius` about a to b, narrowing to a joint at an end.
struct EnvelopeSegment {
  Eigen::Vector3d a, b;
  double radius;
  bool joint_a, joint_b;
};

// Whether world point p lies in the body placed at X_WS (its axis along the shape's z).
bool contains(const Shape& shape, const Pose& X_WS, const Eigen::Vector3d& p) {
  const Eigen::Vector3d s = X_WS.inverse() * p;
  const double h = 0.5 * shape.length;
  constexpr double kTol = 1e-9;
  switch (shape.type) {
    case Shape::Type::kCapsule:
      return (s - Eigen::Vector3d(0, 0, std::clamp(s.z(), -h, h))).norm() <= shape.radius + kTol;
    case Shape::Type::kCylinder:
      return std::abs(s.z()) <= h + kTol && s.head<2>().norm() <= shape.radius + kTol;
    default:
      ADD_FAILURE() << "a UR body that is neither a capsule nor a cylinder";
      return false;
  }
}

TEST(UrModelBodies, CoverEachLinksPublishedEnvelope) {
  for (const auto& envelope : kEnvelopes) {
    const kinematics::UrModel model = kinematics::urModel(envelope.robot);
    const RobotGeometry geometry = robotGeometry(envelope.robot);
    EXPECT_EQ(geometry.robot, envelope.robot);
    const double so = envelope.shoulder_plane;
    const double fo = envelope.forearm_plane;
    const auto& r = envelope.radius;
    const auto& e = envelope.extent;
    Random rng(2026);
    int uncovered = 0;
    for (int trial = 0; trial < 100 && uncovered == 0; ++trial) {
      kinematics::Configuration q;
      for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
      const kinematics::LinkFrames X = kinematics::forwardKinematics(model, q);
      const auto point = [&](std::size_t frame, double along) -> Eigen::Vector3d {
        return X[frame].translation() + along * X[frame].linear().col(2);
      };
      // A housing's axis from `lo` to `hi` (the joints it links), stretched to its extent
      // [from, to]: an end the extent does not pass is a joint.
      const auto housing = [&](std::size_t frame, double lo, double hi, double from, double to,
                               double radius) {
        return EnvelopeSegment{point(frame, std::min(lo, from)), point(frame, std::max(hi, to)),
                               radius, from >= lo, to <= hi};
      };
      const double d1 = model.dh.d1, d4 = model.dh.d4, d5 = model.dh.d5, d6 = model.dh.d6;
      const std::array<EnvelopeSegment, 9> segments = {
          // The base axis from the mounting surface (not a joint: the base sits on it).
          EnvelopeSegment{point(0, 0), point(0, std::max(d1, d1 + e[0].second)), r[0], false,
                          e[0].second <= 0},
          housing(1, 0, so, so + e[1].first, so + e[1].second, r[1]),
          EnvelopeSegment{point(1, so), point(2, so), r[2], true, true},
          housing(2, fo, so, fo + e[2].first, fo + e[2].second, r[3]),
          EnvelopeSegment{point(2, fo), point(3, fo), r[4], true, true},
          housing(3, fo, d4, fo + e[3].first, fo + e[3].second, r[5]),
          housing(4, 0, d5, e[4].first, e[4].second, r[6]),
          housing(5, 0, envelope.flange_from, e[5].first, e[5].second, r[7]),
          EnvelopeSegment{point(5, envelope.flange_from), point(5, d6), r[8], true, false},
      };
      for (std::size_t k = 0; k < segments.size(); ++k) {
        const EnvelopeSegment& s = segments[k];
        const double length = (s.b - s.a).norm();
        const Eigen::Vector3d along = (s.b - s.a) / length;
        const Eigen::Vector3d across = along.unitOrthogonal();
        for (int i = 0; i < 40; ++i) {
          const double t = rng.uniform(0, length);
          const double to_joint = std::min(s.joint_a ? t : length, s.joint_b ? length - t : length);
          const double radius = s.radius * std::min(1.0, to_joint / s.radius);
          const double turn = rng.uniform(0, 2 * M_PI);
          const Eigen::Vector3d p =
              s.a + t * along + radius * (Eigen::AngleAxisd(turn, along) * across);
          bool inside = false;
          for (const Body& body : geometry.bodies) {
            const Pose X_WS = X[static_cast<std::size_t>(body.link)] * body.X_LS;
            inside = inside || contains(body.shape, X_WS, p);
          }
          if (!inside) {
            ++uncovered;
            ADD_FAILURE() << envelope.robot << ": segment " << k << " at " << t << " of " << length
                          << " m, radius " << radius << ", q " << q.transpose();
            break;
          }
        }
      }
    }
    EXPECT_EQ(uncovered, 0) << envelope.robot;
  }
}

}  // namespace
}  // namespace multigoal::collision
