#pragma once
/// \file
/// \brief The hybrid family: a sampling planner finds a path to the goal set, then the goal-set
/// optimiser refines it, the way practitioners combine the two (OMPL then TrajOpt in Tesseract,
/// a graph seed then optimisation in cuRobo). The sampled path is the optimiser's first start
/// (its vertices the initial path's via configurations, so that the optimiser begins in the
/// sampled path's homotopy class, which a local method cannot change), its length the bound
/// the optimiser's other starts must beat; the result is the shortest path found (sampled,
/// optimised, or optimised and short-cut).
///
/// The budget is split in three: the sampling planner runs until it has a path and
/// `seed_fraction` of the budget is spent (the whole budget if it finds none); the optimiser
/// runs for at most `refine_fraction` of it; the optimiser's path, when it is the best, is
/// short-cut (OMPL's simplifier, seeded from `seed`: short-cuts and vertex reduction, one
/// motion check a try, about 120 for the optimiser's 60 waypoints; an iteration budget does not
/// count them, a time budget must have time left to begin them and may end them late by their
/// milliseconds); the sampling planner then goes on, its tree kept, with what is left, an
/// RRTConnect* seeder from the best path (HybridOptions::hand_back). With an
/// iteration budget N, the sampling planner's iterations and the optimiser's solver iterations are
/// counted together against N (the shares as fractions of N), so that a run is repeatable for a
/// seed.

#include <ompl/base/Planner.h>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/best_so_far.h"
#include "multigoal/planners/budget.h"

namespace multigoal::planners {

struct HybridOptions {
  std::string seeder = "RRTConnect*+S";  ///< A sampling planner of the factory.
  /// \brief The share of the budget the sampling planner keeps once it has a path.
  double seed_fraction = 0.25;
  /// \brief The most of the budget the optimiser may take; the sampling planner goes on with
  /// what it leaves. (The optimiser's objective trades length for clearance, so a short-cut
  /// sampled path is rarely shortened by it, while the sampling planner's own improvements go
  /// on: measured, issue 14.)
  double refine_fraction = 0.25;
  /// \brief How the optimiser refines: with the clearance and segment-length constraints
  /// (SolverOptions::use_constraints) keeping the path clear, and the obstacle and
  /// self-collision costs weighted this much instead of the optimiser's own weights, so that
  /// smoothness (for evenly spaced waypoints, length squared) is what is minimised. The
  /// optimiser's own weights trade length for clearance: from a short-cut sampled path they
  /// gave paths no shorter than it (docs/benchmarks.md). A negative weight keeps the optimiser's
  /// own weights and form.
  double refine_cost_weight = 0.1;
  /// \brief Hand the best path, when it is the optimiser's (short-cut), to an RRTConnect*
  /// seeder before it goes on (RRTConnectStar::addPath), so that its informed samples, pruning
  /// and short-cuts work on that path rather than on its own longer one. The discrete mode's
  /// paths end at a goal configuration of the set and are handed; the continuous mode's end
  /// anywhere on the goal pose or region, which is no vertex of the seeder's goal tree, and
  /// are not. Shorter more often than longer against the seeder going on from its own path,
  /// every mean inside its interval (docs/benchmarks.md).
  bool hand_back = true;
};

class HybridPlanner : public ompl::base::Planner, public RecordsBestSoFar {
 public:
  /// \brief `world` must outlive the planner; the goal must be a GoalSetStates. `budget` is the
  /// one split between the phases (with an iteration budget solve()'s condition should not
  /// terminate); `optimiser.max_seconds` and `max_iterations` are set by the hybrid for its
  /// optimiser phase. `seed` seeds the sampling planner. Throws InvalidArgument for an unknown
  /// seeder, a fraction outside (0, 1] or an unbounded budget.
  HybridPlanner(const ompl::base::SpaceInformationPtr& si,
                std::shared_ptr<const collision::CollisionWorld> world,
                optimisation::OptimiserOptions optimiser, HybridOptions hybrid, std::uint64_t seed,
                const Budget& budget);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

  /// \brief Each improvement of the best path, in order (sampled and optimised alike).
  const std::vector<BestSoFar>& record() const override { return improvements_; }
  /// \brief The run's end: its seconds, iterations (sampling plus solver) and best path.
  const BestSoFar& end() const override { return final_; }
  /// \brief The sampling planner's path, before the optimiser (empty: none found), and the
  /// seconds and iterations of that phase.
  const BestSoFar& sampled() const { return sampled_; }
  /// \brief The optimiser's result (no feasible result when the sampling phase found no path).
  const optimisation::OptimisationResult& optimised() const { return optimised_; }
  /// \brief The optimiser's best path short-cut, when the optimiser's path was the best, whether
  /// or not it came out shorter (empty: it was not the best, or the time budget or the
  /// termination condition had ended the run); the seconds and iterations by then.
  const BestSoFar& shortcut() const { return shortcut_; }

 private:
  class Run;         ///< One solve(): its phases, in order, over one shared iteration count.
  void forgetRun();  ///< The last run's record and results, gone.
  std::shared_ptr<const collision::CollisionWorld> world_;
  optimisation::OptimiserOptions optimiser_;
  HybridOptions hybrid_;
  std::uint64_t seed_;
  Budget budget_;
  std::vector<BestSoFar> improvements_;
  BestSoFar final_, sampled_, shortcut_;
  optimisation::OptimisationResult optimised_;
  double best_cost_;
  double first_solution_time_ = -1.0;
};

}  // namespace multigoal::planners
