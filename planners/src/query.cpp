#include "multigoal/planners/query.h"

#include <vector>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"

namespace multigoal::planners {

std::uint64_t runSeed(std::uint64_t seed, std::size_t query) {
  return mixSeeds(seed, static_cast<std::uint64_t>(query));
}

PreparedQuery prepareQuery(const tasks::Task& task, const tasks::TaskContext& context,
                           std::size_t query, const GoalChoice& choice,
                           collision::CollisionWorld::Checker checker) {
  if (query >= task.queries.size()) {
    throw InvalidArgument("query " + std::to_string(query) + ": the task has " +
                          std::to_string(task.queries.size()) + " queries");
  }
  const tasks::Query& q = task.queries[query];
  auto world =
      std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task, context, query));
  world->setChecker(checker);

  PreparedQuery prepared;
  prepared.index = query;
  prepared.start = q.start;
  prepared.start_problem = collision::startProblem(*world, q.start);
  prepared.seed = runSeed(choice.seed, query);
  prepared.optimiser.setTool(context.tool);
  if (q.has_region) prepared.optimiser.free_axis_W = q.region.free_axis_W;

  const goalsets::GoalSet computed = tasks::goalSet(task, context, query);
  std::vector<goalsets::GoalConfiguration> pool;
  for (const auto& g : computed) {
    if (!choice.collision_free || world->isValid(g.q)) pool.push_back(g);
  }
  prepared.pool = goalsets::GoalSet(pool, computed.flangePoses());
  if (computed.empty()) {
    prepared.no_goals = "no goal configuration: the goal poses are out of reach within profile '" +
                        context.limits.name + "'";
  } else if (pool.empty()) {
    std::string contacts;
    const goalsets::GoalSet closest = computed.closest(q.start, 3);
    for (const auto& g : closest) {
      contacts += (contacts.empty() ? "" : "; ") + collision::refusal(*world, g.q, false);
    }
    prepared.no_goals = "every one of the " + std::to_string(computed.size()) +
                        " goal configurations is in contact (the closest: " + contacts + ")";
  }
  prepared.ranked = prepared.pool.rankedFrom(q.start);
  prepared.goals = goalsets::select(prepared.pool, choice.select,
                                    choice.count.of(prepared.pool.size()), prepared.seed, q.start);
  prepared.world = std::move(world);
  return prepared;
}

}  // namespace multigoal::planners
