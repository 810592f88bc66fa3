#include <iomanip>
#include <memory>
#include <ostream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/kinematics/inverse_kinematics.h"

namespace multigoal::cli {

Command addIkCommand(CLI::App& app) {
  struct Options {
    std::string robot = "ur5";
    std::vector<std::string> pose;
    double q6_hint = 0.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("ik", "Analytic IK: every solution for a flange pose, as CSV");
  cmd->add_option("--robot", opt->robot, "Robot name (ur3, ur5, ...) or robot file")
      ->capture_default_str();
  cmd->add_option("--pose", opt->pose, "Flange pose in the base frame: X Y Z QW QX QY QZ")
      ->required()
      ->allow_extra_args(false)
      ->expected(0, 32);
  cmd->add_option("--q6", opt->q6_hint, "q6 to use at a wrist singularity (rad)")
      ->capture_default_str();

  return [opt](std::ostream& out) {
    checkAngle(opt->q6_hint, "--q6");
    const kinematics::Pose pose = parsePose(opt->pose, "--pose");
    const kinematics::UrModel model = kinematics::urModel(opt->robot);
    const kinematics::IkSolutions solutions =
        kinematics::inverseKinematics(model, pose, opt->q6_hint);
    if (solutions.empty()) throw std::domain_error("pose unreachable");
    out << "ik_index,q1,q2,q3,q4,q5,q6\n" << std::setprecision(12);
    for (int s = 0; s < solutions.count; ++s) {
      out << solutions.branch[static_cast<std::size_t>(s)];
      for (int j = 0; j < kinematics::kNumJoints; ++j) {
        out << ',' << solutions.q[static_cast<std::size_t>(s)][j] + 0.0;  // + 0.0: no "-0"
      }
      out << '\n';
    }
    return static_cast<int>(kExitOk);
  };
}

}  // namespace multigoal::cli
