#pragma once
/// \file
/// \brief One planning run by any registered planner, of either family, on one problem: the
/// road the comparison's runs and the `plan` command share. Every planner is made by the
/// registry as an ompl::base::Planner and solved on the problem's ProblemDefinition; the
/// result is the sampling family's PlanResult (path, length, anytime record, checkpoints),
/// every path re-checked by the exact referee.

#include <cstdint>
#include <vector>

#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/plan.h"
#include "multigoal/tasks/task.h"

namespace multigoal::planners {

/// \brief The optimiser's options a task's query implies: the task's tool, and the free axis of
/// the query's goal region when it has one (the rest at their defaults).
optimisation::OptimiserOptions taskOptions(const tasks::TaskContext& context,
                                           const tasks::Query& query);

/// \brief Runs `id` on `problem` within `budget`. The sampling family: sampling::plan. The
/// optimiser: OptimiserPlanner with `optimiser` (tool, free axis; its mode and backend are
/// `id`'s), one start per goal nearest first (in the discrete mode skipping goals the lower
/// bound rules out); a time budget bounds all starts (no start begins after it), an iteration
/// budget the solver iterations summed over the starts (a start that begins under it runs to
/// its own end). At each checkpoint (in the budget's unit) the best path of the starts
/// finished by then; at the last, the optimiser's result. The hybrid (HybridPlanner): the
/// budget split between its sampling planner and its optimiser, at each checkpoint its best
/// path by then. Every family's anytime record is what the planner tells OMPL's
/// intermediate-solution callback. An optimiser run (not the sampling family's, not the hybrid)
/// may have an unbounded time budget (seconds = infinity: every start runs), and with
/// `optimiser_result` its OptimisationResult (starts, cost, stop reason) is put there; the
/// path to report is the PlanResult's, which the referee passed.
sampling::PlanResult plan(const sampling::Problem& problem, const PlannerId& id,
                          const sampling::Budget& budget, std::uint64_t seed,
                          const std::vector<double>& checkpoints = {},
                          const optimisation::OptimiserOptions& optimiser = {},
                          optimisation::OptimisationResult* optimiser_result = nullptr);

}  // namespace multigoal::planners
