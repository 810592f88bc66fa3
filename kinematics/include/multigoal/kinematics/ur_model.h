#pragma once
/// \file
/// \brief UR-family arm models from their DH tables, kept as data in data/robots/*.yaml.

#include <array>
#include <string>
#include <vector>

#include "multigoal/kinematics/types.h"

namespace multigoal::kinematics {

/// \brief The standard-DH parameters of a UR arm: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
/// with alpha = [pi/2, 0, 0, pi/2, -pi/2, 0] and the remaining d and a zero.
struct DhParameters {
  double d1 = 0.0;
  double a2 = 0.0;
  double a3 = 0.0;
  double d4 = 0.0;
  double d5 = 0.0;
  double d6 = 0.0;
};

/// \brief A constant description of one UR-family arm. Kinematics are free functions taking it.
struct UrModel {
  std::string name;           ///< Short name, for example "ur5".
  DhParameters dh;            ///< DH lengths in metres.
  Configuration lower_limit;  ///< Hardware joint position limits (rad), inclusive.
  Configuration upper_limit;
  Configuration max_velocity;      ///< Joint speed limits (rad/s).
  Configuration max_acceleration;  ///< Joint acceleration limits (rad/s^2): a documented choice.

  /// \brief d_i of the DH table, i in 1..6.
  double d(int i) const;
  /// \brief a_i of the DH table, i in 1..6.
  double a(int i) const;
  /// \brief alpha_i of the DH table, i in 1..6.
  static double alpha(int i);
};

/// \brief The joints' names, base to flange, as the UR description (ur_description) and its
/// controllers name them: the names in MoveIt's messages and in a JointTrajectory.
inline constexpr std::array<const char*, 6> kUrJointNames = {
    "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

/// \brief Loads a robot file. Throws DataError naming the file, line and key on malformed data
/// (missing keys, non-numbers, wrong counts, lower limit above upper, non-positive speeds).
UrModel loadUrModel(const std::string& path);

/// \brief Loads a robot by short name ("ur5") from the data directory, or by path.
UrModel urModel(const std::string& name_or_path);

/// \brief The short names of the robot files in the data directory.
std::vector<std::string> knownUrModels();

}  // namespace multigoal::kinematics
