#pragma once
/// \file
/// \brief A timed trajectory as ROS's trajectory_msgs/JointTrajectory in YAML, the message a
/// joint trajectory controller (ros2_control's joint_trajectory_controller, MoveIt's
/// execution) takes: joint names, and per point positions, velocities, accelerations and
/// time_from_start.
///
/// The text is laid out as `ros2 topic echo` prints the message (block lists, `effort: []`,
/// durations as {sec, nanosec}, a header with a zero stamp: "start now"; strings quoted), so
/// that `ros2 topic pub` and any YAML reader take it. Every number is written in the shortest
/// form that reads back to the same double, with a decimal point in it (a float64 field: "1.0",
/// "1.0e-05", which YAML 1.1 and 1.2 readers alike take for floats).

#include <ostream>
#include <string>
#include <vector>

#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::trajectory {

/// \brief Writes `samples` (time_from_start t, q, qd, qdd, as TimeOptimalTrajectory samples
/// them) as one JointTrajectory. `time_from_start` is split into whole seconds and nanoseconds,
/// rounded to the nearest nanosecond. Throws InvalidArgument for no samples, a joint count
/// that is not `joint_names.size()` (positions, velocities and accelerations alike), a time
/// that is negative, not finite, beyond 2^31 s or before the previous sample's, or a value that
/// is not finite.
void writeJointTrajectoryYaml(const std::vector<TrajectorySample>& samples,
                              const std::vector<std::string>& joint_names, std::ostream& out,
                              const std::string& frame_id = "");

}  // namespace multigoal::trajectory
