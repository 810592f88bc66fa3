#include "bindings.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "arguments.h"
#include "loaded_task.h"
#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/collision/path_referee.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::python {

using kinematics::Path;

void bindTrajectory(py::module_& m) {
  m.def(
      "time_parameterise",
      [](const py::handle& path, const py::handle& robot_arg, const py::handle& deviation_arg,
         const py::handle& rate_arg, const std::shared_ptr<LoadedTask>& task,
         const py::handle& query_arg, const py::handle& velocity_scale_arg,
         const py::handle& acceleration_scale_arg) {
        const std::string robot = robot_arg.is_none() ? "" : textArg(robot_arg, "robot");
        const double deviation = numberArg(deviation_arg, "deviation");
        const double rate = numberArg(rate_arg, "rate");
        const double velocity_scale = numberArg(velocity_scale_arg, "velocity_scale");
        const double acceleration_scale = numberArg(acceleration_scale_arg, "acceleration_scale");
        for (const auto& [scale, name] : {std::pair{velocity_scale, "velocity_scale"},
                                          std::pair{acceleration_scale, "acceleration_scale"}}) {
          if (!(scale > 0.0 && scale <= 1.0)) {
            throw InvalidArgument(std::string(name) + ": " + formatDouble(scale) +
                                  " is not in (0, 1]");
          }
        }
        const long query = queryArg(query_arg);
        const Path p = pathFrom(path);
        // The task's robot: another one named beside it is a mistake, not a choice.
        if (task && !robot.empty() && robot != task->task.robot) {
          throw InvalidArgument("robot: '" + robot + "' is not the task's robot '" +
                                task->task.robot + "'; give one of them");
        }
        const auto model =
            task ? task->context.model : kinematics::urModel(robot.empty() ? "ur5" : robot);
        trajectory::Waypoints w;
        for (const auto& q : p) {
          if (w.empty() || (q - w.back()).norm() > 0.0) w.push_back(q);
        }
        const Eigen::VectorXd v = model.max_velocity * velocity_scale;
        const Eigen::VectorXd a = model.max_acceleration * acceleration_scale;
        trajectory::TimeOptimalOptions options;
        options.max_deviation = deviation;
        std::optional<trajectory::TimeOptimalTrajectory> traj;
        if (task) {
          task->query(query);  // in range
          const collision::PathReferee referee(
              tasks::collisionWorld(task->task, task->context, static_cast<std::size_t>(query)));
          collision::CheckedTrajectory checked =
              collision::checkedTimeOptimal(referee, w, v, a, options);
          if (!checked.trajectory) {
            throw InvalidArgument("path: in collision in query " + std::to_string(query) + " of " +
                                  task->task.name + ": " + checked.problem);
          }
          traj = std::move(checked.trajectory);
        } else {
          traj.emplace(w, v, a, options);
        }
        const auto samples = traj->sampleAtRate(rate);
        const auto n = static_cast<py::ssize_t>(samples.size());
        py::array_t<double> t(n);
        py::array_t<double> q({n, static_cast<py::ssize_t>(6)});
        py::array_t<double> qd({n, static_cast<py::ssize_t>(6)});
        py::array_t<double> qdd({n, static_cast<py::ssize_t>(6)});
        auto tw = t.mutable_unchecked<1>();
        auto qw = q.mutable_unchecked<2>();
        auto qdw = qd.mutable_unchecked<2>();
        auto qddw = qdd.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i) {
          const auto& s = samples[static_cast<std::size_t>(i)];
          tw(i) = s.t;
          for (int j = 0; j < 6; ++j) {
            qw(i, j) = s.q[j];
            qdw(i, j) = s.qd[j];
            qddw(i, j) = s.qdd[j];
          }
        }
        return py::make_tuple(traj->duration(), t, q, qd, qdd);
      },
      py::arg("path"), py::arg("robot") = py::none(), py::arg("deviation") = 0.1,
      py::arg("rate") = 100.0, py::arg("task") = nullptr, py::arg("query") = 0,
      py::arg("velocity_scale") = 1.0, py::arg("acceleration_scale") = 1.0,
      "The time-optimal trajectory along the path (Kunz and Stilman) under the robot's joint "
      "limits, scaled by `velocity_scale` and `acceleration_scale` (each in (0, 1], as MoveIt's "
      "scaling factors): (duration s, sample times, then N x 6 positions, velocities and "
      "accelerations at `rate` Hz). With `task` (and `query`), the task's robot (`robot` may "
      "only name it), and the motion checked in that query's world by the exact referee: a "
      "blend that touches is shrunk until clear; a path in collision is a ValueError. Without "
      "a task, `robot` (default ur5) and the motion is not checked.");
}

}  // namespace multigoal::python
