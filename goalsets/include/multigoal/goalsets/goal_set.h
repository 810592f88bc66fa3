#pragma once
/// \file
/// \brief The goal set that every planner consumes: the IK solutions of the task goals, each
/// expanded into its equivalent configurations (ComputeGoalConfigurations of Paulin et al.),
/// with the tags that tell where each configuration came from, and selection policies.
/// No planner or solver types here: sampling/ and optimisation/ adapt this one type.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/goalsets/joint_limits.h"
#include "multigoal/kinematics/types.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::goalsets {

using kinematics::Pose;

/// \brief One goal configuration and its origin.
struct GoalConfiguration {
  Configuration q;
  int pose_index = 0;        ///< Which task pose (flange pose) it reaches.
  int ik_index = 0;          ///< IK branch code, 4 * shoulder + 2 * wrist + elbow (0..7).
  int equivalent_index = 0;  ///< Position among the equivalents of its IK solution.
  /// \brief 1-based rank by joint-space distance to the start over the whole set (1 = closest),
  /// 0 when no start has been given.
  int rank = 0;
  double distance = 0.0;  ///< Euclidean joint-space distance to the start (when ranked).
};

/// \brief A value type: goal configurations plus the flange poses they reach.
class GoalSet {
 public:
  GoalSet() = default;
  GoalSet(std::vector<GoalConfiguration> goals, std::vector<Pose> flange_poses);

  std::size_t size() const { return goals_.size(); }
  bool empty() const { return goals_.empty(); }
  const GoalConfiguration& operator[](std::size_t i) const { return goals_[i]; }
  const std::vector<GoalConfiguration>& goals() const { return goals_; }
  /// \brief Flange poses X_BF, indexed by GoalConfiguration::pose_index.
  const std::vector<Pose>& flangePoses() const { return flange_poses_; }

  auto begin() const { return goals_.begin(); }
  auto end() const { return goals_.end(); }

  /// \brief A copy with rank and distance filled in for `start`. Ties in distance are broken by
  /// position in the set, so ranks are a permutation of 1..size().
  GoalSet rankedFrom(const Configuration& start) const;

  /// \brief Index of the goal nearest to q in joint space (the first of equals); the set must
  /// not be empty.
  std::size_t nearest(const Configuration& q) const;

  /// \brief The `n` closest goals to `start`, closest first (ranks filled). n >= size(): all.
  GoalSet closest(const Configuration& start, std::size_t n) const;

  /// \brief `n` goals drawn without replacement with `seed`, in draw order (a partial
  /// Fisher-Yates shuffle: the same seed and set give the same goals on every platform).
  /// Ranks are filled when `start` is given. n >= size(): all, shuffled.
  GoalSet random(std::size_t n, std::uint64_t seed,
                 const std::optional<Configuration>& start = std::nullopt) const;

 private:
  std::vector<GoalConfiguration> goals_;
  std::vector<Pose> flange_poses_;
};

/// \brief How many goal configurations a planner is handed: N >= 1, or all of the set it is
/// selected from. Spelt "32" or "all" (runs files, sweep ids, the command line).
class GoalCount {
 public:
  /// \brief N goals; InvalidArgument for 0.
  explicit GoalCount(std::size_t n);
  static GoalCount all();
  /// \brief "32" or "all"; nothing for anything else ("0", "-1", "3x", "").
  static std::optional<GoalCount> parse(const std::string& text);

  bool isAll() const { return n_ == 0; }
  /// \brief N; nothing for all.
  std::optional<std::size_t> count() const {
    return isAll() ? std::nullopt : std::optional<std::size_t>(n_);
  }
  /// \brief N, or `pool` for all.
  std::size_t of(std::size_t pool) const { return isAll() ? pool : n_; }
  std::string toString() const;

  friend bool operator==(GoalCount a, GoalCount b) { return a.n_ == b.n_; }
  friend bool operator!=(GoalCount a, GoalCount b) { return a.n_ != b.n_; }
  /// \brief Ascending N, all last.
  friend bool operator<(GoalCount a, GoalCount b) { return a.rank() < b.rank(); }

 private:
  GoalCount() = default;
  std::size_t rank() const { return isAll() ? static_cast<std::size_t>(-1) : n_; }
  std::size_t n_ = 0;  // 0: all
};

/// \brief How a planner is handed a subset of the goal set.
enum class Selection { kClosest, kRandom, kAll };

/// \brief Parses "closest", "random" or "all"; nothing otherwise.
std::optional<Selection> parseSelection(const std::string& text);
const char* toString(Selection selection);

/// \brief Applies a selection: closest-N (needs `start`), random-N with `seed`, or all (ranked
/// when `start` is given).
GoalSet select(const GoalSet& set, Selection selection, std::size_t n, std::uint64_t seed,
               const std::optional<Configuration>& start);

/// \brief A task pose of the tool centre point, and which IK branch (arm posture) it is to be
/// reached with: -1 for every branch.
struct GoalPose {
  Pose X_WT = Pose::Identity();
  int branch = -1;
};

/// \brief ComputeGoalConfigurations for goal poses that may each name one IK branch (the vine
/// task's "arm poses"); otherwise as below.
GoalSet computeGoalConfigurations(const kinematics::UrModel& model, const JointLimits& limits,
                                  const std::vector<GoalPose>& goal_poses, const Pose& X_FT,
                                  double q6_hint = 0.0);

/// \brief ComputeGoalConfigurations: for each task pose X_WT of the tool centre point, the
/// flange pose X_BF = X_WT * X_FT^-1, its analytic IK solutions, and for each solution every
/// equivalent configuration inside `limits`. Unreachable poses contribute nothing.
/// `q6_hint` resolves wrist singularities (see inverseKinematics).
GoalSet computeGoalConfigurations(const kinematics::UrModel& model, const JointLimits& limits,
                                  const std::vector<Pose>& task_poses,
                                  const Pose& X_FT = Pose::Identity(), double q6_hint = 0.0);

}  // namespace multigoal::goalsets
