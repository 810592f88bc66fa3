#include "multigoal/trajectory/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal::trajectory {
namespace {

// A float64 field's value: the shortest text that reads back, with a point in its mantissa
// ("1" is an integer to YAML, and "1e-05" a string to YAML 1.1 readers such as PyYAML, which
// `ros2 topic pub` uses; "1.0e-05" is a float to both).
std::string floatText(double value) {
  std::string text = formatDouble(value);
  if (text.find('.') == std::string::npos) text.insert(std::min(text.find('e'), text.size()), ".0");
  return text;
}

// A YAML single-quoted scalar (quotes doubled): the header's frame and the joint names.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

}  // namespace

void writeJointTrajectoryYaml(const std::vector<TrajectorySample>& samples,
                              const std::vector<std::string>& joint_names, std::ostream& out,
                              const std::string& frame_id) {
  if (samples.empty()) throw InvalidArgument("JointTrajectory: no samples");
  const auto n = static_cast<Eigen::Index>(joint_names.size());
  double previous = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    const std::string at = "JointTrajectory: sample " + std::to_string(i);
    if (s.q.size() != n || s.qd.size() != n || s.qdd.size() != n) {
      throw InvalidArgument(at + ": expected " + std::to_string(n) + " joints");
    }
    // int32 seconds in builtin_interfaces/Duration.
    if (!(s.t >= 0.0 && s.t < 2147483648.0)) {
      throw InvalidArgument(at + ": time_from_start outside [0, 2^31) s");
    }
    if (s.t < previous) throw InvalidArgument(at + ": time_from_start before the previous one");
    previous = s.t;
    if (!s.q.allFinite() || !s.qd.allFinite() || !s.qdd.allFinite()) {
      throw InvalidArgument(at + ": a value that is not finite");
    }
  }
  out << "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: " << quoted(frame_id)
      << "\njoint_names:\n";
  for (const std::string& name : joint_names) out << "- " << quoted(name) << '\n';
  out << "points:\n";
  for (const TrajectorySample& s : samples) {
    const auto list = [&](const char* first_line, const Eigen::VectorXd& v) {
      out << first_line;
      for (Eigen::Index j = 0; j < n; ++j) out << "  - " << floatText(v[j]) << '\n';
    };
    list("- positions:\n", s.q);
    list("  velocities:\n", s.qd);
    list("  accelerations:\n", s.qdd);
    // Whole nanoseconds, rounded; 999999999.6 ns carries into the next second.
    auto sec = static_cast<std::int64_t>(std::floor(s.t));
    auto nanosec = static_cast<std::int64_t>(std::llround((s.t - static_cast<double>(sec)) * 1e9));
    if (nanosec >= 1000000000) {
      ++sec;
      nanosec -= 1000000000;
    }
    out << "  effort: []\n  time_from_start:\n    sec: " << sec << "\n    nanosec: " << nanosec
        << '\n';
  }
}

}  // namespace multigoal::trajectory
