#pragma once
/// \file
/// \brief Every planner of both families under one spelling, and the one place a planner is
/// made from its name. The sweep, `plan`, `optimise`, the report and the OMPL logs all read
/// names through here, so that a planner is spelt the same in a runs file, a summary.json and
/// an OMPL benchmark log.
///
/// Spellings: the sampling factory's names (`RRTConnect*+S`, `RRTConnect`, `BIT*`, ...), and
/// the goal-set optimiser as `optimiser-MODE` (Ipopt, the default backend) or
/// `optimiser-MODE-BACKEND` for another backend (MODE discrete or continuous; BACKEND nlopt,
/// nlopt-auglag or ceres), and the hybrid (RRTConnect*+S, then that optimiser from its path)
/// as `hybrid-MODE` or `hybrid-MODE-BACKEND`. A backend that cannot solve a mode
/// (optimisation::unsupportedMode) has no name in either family.

#include <ompl/base/Planner.h>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/collision/collision_world.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/budget.h"
#include "multigoal/planners/hybrid_planner.h"

namespace multigoal::planners {

enum class Family {
  kSampling,   ///< The sampling factory's planners (sampling::makePlanner).
  kOptimiser,  ///< The goal-set optimiser (planners::OptimiserPlanner).
  kHybrid,     ///< A sampling planner, then the optimiser (planners::HybridPlanner).
};

/// \brief A planner as the registry knows it. `name` is its one spelling; `mode` and
/// `backend` are the optimiser's (ignored for the sampling family).
struct PlannerId {
  Family family = Family::kSampling;
  std::string name;
  optimisation::GoalMode mode = optimisation::GoalMode::kDiscrete;
  optimisation::Backend backend = optimisation::Backend::kIpopt;
};

inline bool operator==(const PlannerId& a, const PlannerId& b) {
  return a.family == b.family && a.name == b.name && a.mode == b.mode && a.backend == b.backend;
}
inline bool operator!=(const PlannerId& a, const PlannerId& b) { return !(a == b); }

/// \brief The optimiser's spelling for a mode and backend: `optimiser-discrete`,
/// `optimiser-continuous-nlopt`. Throws InvalidArgument when the backend cannot solve the mode.
std::string optimiserName(optimisation::GoalMode mode, optimisation::Backend backend);
/// \brief The hybrid's spelling for the optimiser it ends with: `hybrid-discrete`,
/// `hybrid-continuous-nlopt`. Throws as optimiserName().
std::string hybridName(optimisation::GoalMode mode, optimisation::Backend backend);

/// \brief The planner spelt `name`, or nothing. Only the one spelling is accepted
/// (`optimiser-discrete-ipopt` is not a second name of `optimiser-discrete`).
std::optional<PlannerId> parsePlanner(const std::string& name);

/// \brief parsePlanner() or InvalidArgument "unknown planner 'NAME' (known: ...)" listing
/// `family`'s names (both families' when `family` is unset).
PlannerId plannerId(const std::string& name, std::optional<Family> family = std::nullopt);

/// \brief Every name, the sampling family's first; `family` limits it to one family.
std::vector<std::string> plannerNames(std::optional<Family> family = std::nullopt);

/// \brief The planner a run gets when none is named: the paper's RRTConnect*+S.
inline constexpr const char* kDefaultPlanner = "RRTConnect*+S";

/// \brief "unknown planner 'NAME' (known: ...)" with `family`'s names (both families' when unset).
std::string unknownPlanner(const std::string& name, std::optional<Family> family = std::nullopt);

/// \brief The help line of a --planner option, from the registry's names.
std::string plannerHelp();

/// \brief Each planner's name and one line on what it is, the registry's order: the table the
/// README, `multigoal planners` and Python's planners() show.
std::vector<std::pair<std::string, std::string>> plannerTable();

/// \brief What each run of a planner needs besides the OMPL problem: the world the optimiser
/// computes its distances in (the sampling family checks through the SpaceInformation), the
/// seed, the run's budget (every family takes it here: RRTConnect* and the optimiser count
/// their iterations against an iteration budget, the optimiser bounds its starts by a time
/// budget, the hybrid splits either), the optimiser's options other than mode, backend and
/// budget (tool, free axis, solver) and the hybrid's split.
struct PlannerSettings {
  std::shared_ptr<const collision::CollisionWorld> world;
  std::uint64_t seed = 1;
  Budget budget;
  optimisation::OptimiserOptions optimiser;
  HybridOptions hybrid;
};

/// \brief The planner as an ompl::base::Planner on `si`, named `id.name`. The optimiser and the
/// hybrid need `settings.world`; InvalidArgument without it. The hybrid needs a bounded budget to
/// split.
ompl::base::PlannerPtr makePlanner(const PlannerId& id, const ompl::base::SpaceInformationPtr& si,
                                   const PlannerSettings& settings);

}  // namespace multigoal::planners
