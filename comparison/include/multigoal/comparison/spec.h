#pragma once
/// \file
/// \brief What a comparison sweep runs: the spec (task x planner x goal selection x number of
/// goals x seed over the task's queries, recorded at checkpoints), its validation, the fixed
/// run list, each run's seed, and the default experiment (checkpoints, query spreading) that
/// `multigoal compare` and library users share.
///
/// Planners are spelt as planners::plannerNames() lists them (the registry of every family).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/collision/collision_world.h"
#include "multigoal/core/errors.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/task.h"

namespace multigoal::comparison {

using goalsets::GoalCount;

/// \brief What a sweep's checkpoints count: seconds of planning, or iterations (sampling:
/// planner iterations; optimiser: solver iterations summed over its starts).
enum class BudgetUnit { kSeconds, kIterations };

/// \brief "s" or "iterations", as runs files and sweep.txt write the unit.
const char* toString(BudgetUnit unit);
std::optional<BudgetUnit> parseBudgetUnit(const std::string& text);

struct SweepSpec {
  std::string task = "cubicle";      ///< Name (cubicle, vine) or task file.
  std::vector<std::size_t> queries;  ///< Query indices.
  std::vector<multigoal::planners::PlannerId> planners = {
      multigoal::planners::plannerId("RRTConnect*+S"),
      multigoal::planners::plannerId("optimiser-discrete")};
  /// \brief Closest or random (all of the pool is a goal count, not a selection).
  std::vector<goalsets::Selection> selections = {goalsets::Selection::kRandom,
                                                 goalsets::Selection::kClosest};
  std::vector<GoalCount> goal_counts = {GoalCount(1), GoalCount(5), GoalCount(32)};
  /// \brief Each run's random choices (the random-N subset, the planner's samples) take a seed
  /// mixed from one of these and the query index (runSeed), so that queries draw independently.
  std::vector<std::uint64_t> seeds = {1};
  /// \brief Checkpoints, ascending, in `unit`; the last is the run's budget.
  std::vector<double> checkpoints = {0.1, 0.2, 0.5, 1.0};
  BudgetUnit unit = BudgetUnit::kSeconds;
  /// \brief Select the N goals among the collision-free goal configurations (as a user
  /// checks IK solutions before planning), ranks counted among them; false: among all.
  bool collision_free_goals = true;
  /// \brief Who checks validity and motions for every planner (FCL referees every path).
  collision::CollisionWorld::Checker checker = collision::CollisionWorld::Checker::kSpheres;
  int jobs = 2;
  int shard = 0;  ///< This machine's slice: runs with index % shards == shard.
  int shards = 1;
};

/// \brief One run: what the runs file's key columns hold.
struct RunKey {
  std::string task;
  std::size_t query = 0;
  /// \brief The planner's registry name. Kept as its spelling, not a PlannerId: a runs file
  /// may come from a build with a planner this one lacks, and its report must still read.
  std::string planner;
  goalsets::Selection select = goalsets::Selection::kClosest;
  GoalCount goals = GoalCount(1);  ///< As asked: N or all.
  std::uint64_t seed = 1;
  /// \brief task/query/planner/select/goals/seed
  std::string id() const;
};

/// \brief A spec that cannot run: what() is "FIELD: PROBLEM", `field()` the SweepSpec member
/// (planners, selections, goal_counts, seeds, checkpoints, queries, jobs, shard, task), so that
/// a front end can name its own option for it (the CLI says --goals for goal_counts).
class SpecError : public InvalidArgument {
 public:
  SpecError(const std::string& field, const std::string& problem);
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string field_, problem_;
};

/// \brief The spec's typed fields from their spellings, as a front end reads them (the
/// registry's planner names; closest, random; N or all); SpecError naming the field and the
/// first spelling that is not one.
std::vector<multigoal::planners::PlannerId> parsePlanners(const std::vector<std::string>& names);
std::vector<goalsets::Selection> parseSelections(const std::vector<std::string>& names);
std::vector<GoalCount> parseGoalCounts(const std::vector<std::string>& texts);

/// \brief The most runs one sweep lists (queries x planners x selections x N x seeds, before
/// sharding): the run list is held whole.
inline constexpr std::size_t kMaxRuns = 1'000'000;

/// \brief Validates the spec (planners the registry knows, closest or random, ascending positive
/// checkpoints, queries in range and distinct, at most kMaxRuns runs (field "runs"), a shard
/// within its count); throws SpecError.
void validate(const SweepSpec& spec, const tasks::Task& task);

/// \brief The runs of the spec in their fixed order (query, planner, selection, N, seed), this
/// shard's only: run i belongs to shard i % shards.
std::vector<RunKey> enumerateRuns(const SweepSpec& spec, const std::string& task_name);

/// \brief The seed of a run's random choices (the random goal subset, the planner's samples):
/// the sweep's seed mixed with the query index by SplitMix64's finaliser, so that queries draw
/// independently (with the sweep's seed alone every query would draw its goals at the same
/// places in its list).
std::uint64_t runSeed(const RunKey& key);

/// \brief What fixes a sweep directory's meaning (sweep.txt): budget unit, checkpoints, goal
/// pool, checker and the task's content digest (tasks::taskDigest). Runs of two sweeps with
/// different descriptions never share a file.
std::string sweepDescription(const SweepSpec& spec, const std::string& task_digest,
                             const std::string& task_name);

/// \brief The task digest a sweep description records; "" for one written before digests.
std::string descriptionDigest(const std::string& description);

/// \brief Why the runs of description `old` are not those of `description`, in words: "runs of
/// another task (content digest A against B)" when their task digests differ, "runs of the same
/// task under another name" when only its name does, else "a sweep with other checkpoints or
/// goals (OLD on one line)".
std::string descriptionDifference(const std::string& old, const std::string& description);

/// \brief The default checkpoints of a time budget: 0.1, 0.2, 0.5, 1, 2, 5 and 10 s below it,
/// then the budget. InvalidArgument unless the budget is positive and finite.
std::vector<double> timeCheckpoints(double seconds);

/// \brief The default checkpoints of an iteration budget: 1/10, 1/4 and 1/2 of it (rounded
/// up, each distinct and below it), then the budget. InvalidArgument for 0.
std::vector<double> iterationCheckpoints(std::uint64_t iterations);

/// \brief `count` of a task's `total` queries spread evenly (i * total / count), all of them
/// when `count` >= `total`. InvalidArgument for 0.
std::vector<std::size_t> spreadQueries(std::size_t count, std::size_t total);

}  // namespace multigoal::comparison
