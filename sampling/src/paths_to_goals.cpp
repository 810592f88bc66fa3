#include "multigoal/sampling/paths_to_goals.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "multigoal/core/random.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/planner_factory.h"

namespace multigoal::sampling {
namespace ob = ompl::base;

std::vector<PathToGoal> pathsToDistinctGoals(const ob::SpaceInformationPtr& si,
                                             const kinematics::Configuration& start,
                                             const goalsets::GoalSet& goals, std::size_t count,
                                             std::uint64_t seed,
                                             const std::function<bool(std::size_t)>& stop_run) {
  std::vector<PathToGoal> found;
  std::vector<std::size_t> left;  // indices into `goals` of the goals not yet reached
  for (std::size_t i = 0; i < goals.size(); ++i) left.push_back(i);
  ob::ScopedState<> start_state(si);
  fromConfiguration(start, start_state.get());
  while (found.size() < count && !left.empty()) {
    std::vector<goalsets::GoalConfiguration> subset;
    for (const std::size_t i : left) subset.push_back(goals[i]);
    const auto goal = std::make_shared<GoalSetStates>(
        si, goalsets::GoalSet(std::move(subset), goals.flangePoses()));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start_state.get());
    pdef->setGoal(goal);
    // RRTConnect+S, on its own stream of the seed per run.
    const ob::PlannerPtr planner = makePlanner("RRTConnect+S", si, mixSeeds(seed, found.size()));
    planner->setProblemDefinition(pdef);
    planner->setup();
    const std::size_t run = found.size();
    if (planner->solve(ob::PlannerTerminationCondition([&] { return stop_run(run); })) !=
        ob::PlannerStatus::EXACT_SOLUTION) {
      break;
    }
    const auto& states = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
    PathToGoal p;
    p.path = toPath(states);
    const int at = goal->indexOf(states.back());
    if (at < 0 || p.path.size() < 2) break;  // not a path to the set: no more to take
    p.goal = left[static_cast<std::size_t>(at)];
    left.erase(left.begin() + at);
    found.push_back(std::move(p));
  }
  return found;
}

}  // namespace multigoal::sampling
