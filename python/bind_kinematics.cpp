#include "bindings.h"

#include <cmath>
#include <string>

#include "arguments.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::python {

void bindKinematics(py::module_& m) {
  m.def(
      "ik",
      [](const std::string& robot, const py::handle& flange_pose, double q6_hint) {
        if (!(std::abs(q6_hint) <= 100.0)) {
          throw InvalidArgument("q6_hint: not a finite angle within 100 rad");
        }
        const auto model = kinematics::urModel(robot);
        const auto solutions =
            kinematics::inverseKinematics(model, pose(flange_pose, "pose"), q6_hint);
        py::list out;
        for (int i = 0; i < solutions.count; ++i) {
          out.append(py::make_tuple(Eigen::VectorXd(solutions.q[static_cast<std::size_t>(i)]),
                                    solutions.branch[static_cast<std::size_t>(i)]));
        }
        return out;
      },
      py::arg("robot"), py::arg("pose"), py::arg("q6_hint") = 0.0,
      "Every analytic IK solution of the flange pose (DH frame 6 in the DH base frame), as "
      "(q, branch) pairs; branch = 4 shoulder + 2 wrist + elbow. The pose is a 4x4 matrix or "
      "(position, quaternion w x y z).");

  m.def(
      "forward_kinematics",
      [](const std::string& robot, const py::handle& q) {
        const auto X =
            kinematics::forwardKinematics(kinematics::urModel(robot), configuration(q, "q"))[6];
        return Eigen::Matrix4d(X.matrix());
      },
      py::arg("robot"), py::arg("q"), "The flange pose at q, as a 4x4 matrix.");
}

}  // namespace multigoal::python
