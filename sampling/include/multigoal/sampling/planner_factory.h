#pragma once
/// \file
/// \brief The sampling family's planners: one table of names, what each is, and how it is made.

#include <ompl/base/Planner.h>
#include <cstdint>
#include <string>
#include <vector>

namespace multigoal::sampling {

/// \brief A sampling planner as the table lists it: its one spelling and one line on what it is.
struct SamplingPlanner {
  const char* name;
  const char* description;
};

/// \brief The table, the paper's planner first: RRTConnect*+S, RRTConnect*, RRTConnect+S,
/// MRRTConnect+S, RRTConnect, RRT*, InformedRRT*, BIT*, ABIT*, AIT*, LBTRRT.
const std::vector<SamplingPlanner>& samplingPlanners();

/// \brief The table's names, in its order.
std::vector<std::string> plannerNames();

/// \brief "unknown planner 'NAME' (known: A, B, ...)": the one wording of the error, for the
/// factory and for the registry above both families (planners::plannerId).
std::string unknownPlanner(const std::string& name, const std::vector<std::string>& known);

/// \brief A planner of the table by name. `seed` seeds RRTConnect*'s own generator, the state
/// samplers of `si`'s space (seedStateSamplers) and RRTConnect+S's simplifier, so that
/// RRTConnect, RRTConnect+S and MRRTConnect+S repeat a run too; the other OMPL planners' own
/// generators (RRT*'s goal bias, the informed samplers, LBTRRT's) stay OMPL's, seeded from the
/// clock. Planners that have a "range" parameter (RRTConnect, RRT*, InformedRRT*, LBTRRT) get
/// RRTConnect*'s 0.5 rad, so that every planner extends by the same step (RRTConnect+S and
/// MRRTConnect+S keep OMPL's default, 0.2 x the space's extent). The planner's getName() is
/// `name`. Throws InvalidArgument for an unknown name, listing the known ones. Callers above
/// this library make planners through planners::makePlanner (the registry).
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                   std::uint64_t max_iterations = 0);

}  // namespace multigoal::sampling
