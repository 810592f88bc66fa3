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
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::python {

using kinematics::Path;

void bindTrajectory(py::module_& m) {
  m.def(
      "time_parameterise",
      [](const py::handle& path, const py::handle& robot_arg, const py::handle& deviation_arg,
         const py::handle& rate_arg, const std::shared_ptr<LoadedTask>& task,
         const py::handle& query_arg) {
        const std::string robot = textArg(robot_arg, "robot");
        const double deviation = numberArg(deviation_arg, "deviation");
        const double rate = numberArg(rate_arg, "rate");
        const long query = queryArg(query_arg);
        const Path p = pathFrom(path);
        const auto model = task ? task->context.model : kinematics::urModel(robot);
        trajectory::Waypoints w;
        for (const auto& q : p) {
          if (w.empty() || (q - w.back()).norm() > 0.0) w.push_back(q);
        }
        trajectory::TimeOptimalOptions options;
        options.max_deviation = deviation;
        std::optional<trajectory::TimeOptimalTrajectory> traj;
        if (task) {
          task->query(query);  // in range
          const collision::PathReferee referee(
              tasks::collisionWorld(task->task, task->context, static_cast<std::size_t>(query)));
          collision::CheckedTrajectory checked = collision::checkedTimeOptimal(
              referee, w, model.max_velocity, model.max_acceleration, options);
          if (!checked.trajectory) {
            throw InvalidArgument("path: in collision in query " + std::to_string(query) + " of " +
                                  task->task.name + ": " + checked.problem);
          }
          traj = std::move(checked.trajectory);
        } else {
          traj.emplace(w, model.max_velocity, model.max_acceleration, options);
        }
        const auto samples = traj->sampleAtRate(rate);
        py::array_t<double> t(static_cast<py::ssize_t>(samples.size()));
        py::array_t<double> q(
            {static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(6)});
        auto tw = t.mutable_unchecked<1>();
        auto qw = q.mutable_unchecked<2>();
        for (std::size_t i = 0; i < samples.size(); ++i) {
          tw(static_cast<py::ssize_t>(i)) = samples[i].t;
          for (int j = 0; j < 6; ++j) qw(static_cast<py::ssize_t>(i), j) = samples[i].q[j];
        }
        return py::make_tuple(traj->duration(), t, q);
      },
      py::arg("path"), py::arg("robot") = "ur5", py::arg("deviation") = 0.1,
      py::arg("rate") = 100.0, py::arg("task") = nullptr, py::arg("query") = 0,
      "The time-optimal trajectory along the path (Kunz and Stilman) under the robot's joint "
      "limits: (duration s, sample times, N x 6 positions at `rate` Hz). With `task` (and "
      "`query`), the task's robot, and the motion checked in that query's world by the exact "
      "referee: a blend that touches is shrunk until clear; a path in collision is a "
      "ValueError. Without a task the motion is not checked.");
}

}  // namespace multigoal::python
