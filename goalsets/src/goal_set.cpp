#include "multigoal/goalsets/goal_set.h"

#include <algorithm>
#include <numeric>

#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/core/random.h"
#include "multigoal/goalsets/equivalent_configurations.h"
#include "multigoal/kinematics/inverse_kinematics.h"

namespace multigoal::goalsets {

GoalSet::GoalSet(std::vector<GoalConfiguration> goals, std::vector<Pose> flange_poses)
    : goals_(std::move(goals)), flange_poses_(std::move(flange_poses)) {
  for (const auto& g : goals_) {
    if (g.pose_index < 0 || static_cast<std::size_t>(g.pose_index) >= flange_poses_.size()) {
      throw InvalidArgument("GoalSet: pose_index " + std::to_string(g.pose_index) +
                            " out of range");
    }
  }
}

GoalSet GoalSet::rankedFrom(const Configuration& start) const {
  if (!start.allFinite()) throw InvalidArgument("GoalSet: start configuration is not finite");
  GoalSet out = *this;
  std::vector<std::size_t> order(goals_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (auto& g : out.goals_) g.distance = (g.q - start).norm();
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return out.goals_[a].distance < out.goals_[b].distance;
  });
  for (std::size_t r = 0; r < order.size(); ++r) {
    out.goals_[order[r]].rank = static_cast<int>(r + 1);
  }
  return out;
}

std::size_t GoalSet::nearest(const Configuration& q) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < goals_.size(); ++i) {
    if ((goals_[i].q - q).squaredNorm() < (goals_[best].q - q).squaredNorm()) best = i;
  }
  return best;
}

GoalSet GoalSet::closest(const Configuration& start, std::size_t n) const {
  GoalSet ranked = rankedFrom(start);
  std::vector<GoalConfiguration> picked = ranked.goals_;
  std::sort(picked.begin(), picked.end(),
            [](const GoalConfiguration& a, const GoalConfiguration& b) { return a.rank < b.rank; });
  picked.resize(std::min(n, picked.size()));
  return GoalSet(std::move(picked), flange_poses_);
}

GoalSet GoalSet::random(std::size_t n, std::uint64_t seed,
                        const std::optional<Configuration>& start) const {
  const GoalSet source = start ? rankedFrom(*start) : *this;
  std::vector<GoalConfiguration> pool = source.goals_;
  const std::size_t take = std::min(n, pool.size());
  Random rng(seed);
  for (std::size_t i = 0; i < take; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.index(pool.size() - i));
    std::swap(pool[i], pool[j]);
  }
  pool.resize(take);
  return GoalSet(std::move(pool), flange_poses_);
}

GoalCount::GoalCount(std::size_t n) : n_(n) {
  if (n == 0) throw InvalidArgument("goal count: 0 goals (a run needs at least one)");
}

GoalCount GoalCount::all() { return GoalCount(); }

std::optional<GoalCount> GoalCount::parse(const std::string& text) {
  if (text == "all") return all();
  const auto n = parseInteger(text);
  if (!n || *n < 1) return std::nullopt;
  return GoalCount(static_cast<std::size_t>(*n));
}

std::string GoalCount::toString() const { return isAll() ? "all" : std::to_string(n_); }

std::optional<Selection> parseSelection(const std::string& text) {
  if (text == "closest") return Selection::kClosest;
  if (text == "random") return Selection::kRandom;
  if (text == "all") return Selection::kAll;
  return std::nullopt;
}

const char* toString(Selection selection) {
  switch (selection) {
    case Selection::kClosest:
      return "closest";
    case Selection::kRandom:
      return "random";
    case Selection::kAll:
      return "all";
  }
  return "?";
}

GoalSet select(const GoalSet& set, Selection selection, std::size_t n, std::uint64_t seed,
               const std::optional<Configuration>& start) {
  switch (selection) {
    case Selection::kClosest:
      if (!start) throw InvalidArgument("closest-N selection needs a start configuration");
      return set.closest(*start, n);
    case Selection::kRandom:
      return set.random(n, seed, start);
    case Selection::kAll:
      return start ? set.rankedFrom(*start) : set;
  }
  return set;
}

GoalSet computeGoalConfigurations(const kinematics::UrModel& model, const JointLimits& limits,
                                  const std::vector<GoalPose>& goal_poses, const Pose& X_FT,
                                  double q6_hint) {
  std::vector<GoalConfiguration> goals;
  std::vector<Pose> flange_poses;
  flange_poses.reserve(goal_poses.size());
  const Pose X_TF = X_FT.inverse();
  for (std::size_t p = 0; p < goal_poses.size(); ++p) {
    const Pose X_BF = goal_poses[p].X_WT * X_TF;
    flange_poses.push_back(X_BF);
    const kinematics::IkSolutions ik = kinematics::inverseKinematics(model, X_BF, q6_hint);
    for (int s = 0; s < ik.count; ++s) {
      const int branch = ik.branch[static_cast<std::size_t>(s)];
      if (goal_poses[p].branch >= 0 && branch != goal_poses[p].branch) continue;
      const auto equivalents = equivalentConfigurations(ik.q[static_cast<std::size_t>(s)], limits);
      for (std::size_t e = 0; e < equivalents.size(); ++e) {
        GoalConfiguration g;
        g.q = equivalents[e];
        g.pose_index = static_cast<int>(p);
        g.ik_index = branch;
        g.equivalent_index = static_cast<int>(e);
        goals.push_back(g);
      }
    }
  }
  return GoalSet(std::move(goals), std::move(flange_poses));
}

GoalSet computeGoalConfigurations(const kinematics::UrModel& model, const JointLimits& limits,
                                  const std::vector<Pose>& task_poses, const Pose& X_FT,
                                  double q6_hint) {
  std::vector<GoalPose> goal_poses;
  for (const auto& pose : task_poses) goal_poses.push_back({pose, -1});
  return computeGoalConfigurations(model, limits, goal_poses, X_FT, q6_hint);
}

}  // namespace multigoal::goalsets
