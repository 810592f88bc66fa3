#pragma once
/// \file
/// \brief The OMPL glue: a RealVectorStateSpace with the profile's joint limits (no angle
/// wrapping), validity and motion checks on the collision module, and the GoalSet as OMPL
/// GoalStates that remember each goal's tags.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <memory>
#include <vector>

#include "multigoal/collision/collision_world.h"
#include "multigoal/core/random.h"
#include "multigoal/goalsets/goal_set.h"

namespace multigoal::sampling {

using kinematics::Configuration;
using kinematics::Path;

/// \brief A 6-D RealVectorStateSpace bounded by the limits (joint i in [lower, upper]).
std::shared_ptr<ompl::base::RealVectorStateSpace> makeStateSpace(
    const goalsets::JointLimits& limits);

Configuration toConfiguration(const ompl::base::State* state);
void fromConfiguration(const Configuration& q, ompl::base::State* state);

/// \brief The configurations of OMPL states, in order: a geometric path's getStates(), or the
/// states an intermediate-solution callback is handed.
template <typename StatePointer>
Path toPath(const std::vector<StatePointer>& states) {
  Path path;
  path.reserve(states.size());
  for (const ompl::base::State* s : states) path.push_back(toConfiguration(s));
  return path;
}

/// \brief A path as OMPL's geometric path on `si` (the start first), as a planner adds it to its
/// problem or hands it to the intermediate-solution callback (`getStates()`).
std::shared_ptr<ompl::geometric::PathGeometric> geometricPath(
    const ompl::base::SpaceInformationPtr& si, const Path& path);

/// \brief Tells `pdef`'s intermediate-solution callback, when it has one, of `planner`'s new
/// best path and its cost: OMPL's road for an anytime planner's improvements.
void reportIntermediateSolution(const ompl::base::Planner& planner,
                                const ompl::base::ProblemDefinition& pdef,
                                const ompl::geometric::PathGeometric& path, double cost);
/// \brief The same, to `callback` (nothing when it is empty).
void reportIntermediateSolution(const ompl::base::Planner& planner,
                                const ompl::base::ReportIntermediateSolutionFn& callback,
                                const ompl::geometric::PathGeometric& path, double cost);

/// \brief Sets a problem's intermediate-solution callback for a scope and restores the one it
/// had when the scope ends (the callback a run sets captures the run's locals; a planner that
/// runs another inside it, the hybrid, listens to the inner one's reports and passes them on).
class IntermediateSolutionScope {
 public:
  IntermediateSolutionScope(ompl::base::ProblemDefinition& pdef,
                            ompl::base::ReportIntermediateSolutionFn callback)
      : pdef_(pdef), previous_(pdef.getIntermediateSolutionCallback()) {
    pdef_.setIntermediateSolutionCallback(std::move(callback));
  }
  ~IntermediateSolutionScope() { pdef_.setIntermediateSolutionCallback(previous_); }
  IntermediateSolutionScope(const IntermediateSolutionScope&) = delete;
  IntermediateSolutionScope& operator=(const IntermediateSolutionScope&) = delete;

 private:
  ompl::base::ProblemDefinition& pdef_;
  ompl::base::ReportIntermediateSolutionFn previous_;
};

/// \brief Seeds the state samplers `si`'s space hands out from now on: the k-th one drawn
/// from `seed` mixed with k. OMPL's own samplers draw their seeds from one process-wide
/// generator seeded from the clock, so a run of RRTConnect could not be repeated. (Planners'
/// other generators, such as RRT*'s goal bias and the informed samplers, stay OMPL's.)
void seedStateSamplers(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed);

/// \brief `seed` and a stream index as one seed for ompl::RNG::setLocalSeed (32 bits of
/// mixSeeds).
inline std::uint_fast32_t omplSeed(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<std::uint_fast32_t>(mixSeeds(seed, stream) & 0xFFFFFFFFULL);
}

/// \brief OMPL's path simplifier with its own generator seeded (its short-cuts pick random
/// points), so that a short-cut path repeats for a seed.
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, const ompl::base::GoalPtr& goal,
                   std::uint_fast32_t seed)
      : ompl::geometric::PathSimplifier(si, goal) {
    rng_.setLocalSeed(seed);
  }
};

/// \brief Valid when CollisionWorld::isValid says so (limits, self and world collision).
class CollisionValidityChecker : public ompl::base::StateValidityChecker {
 public:
  CollisionValidityChecker(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const collision::CollisionWorld> world);
  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const collision::CollisionWorld> world_;
};

/// \brief Straight joint-space motions checked by CollisionWorld::isMotionValid (no body point
/// moves more than the world's motion resolution between two checks).
class CollisionMotionValidator : public ompl::base::MotionValidator {
 public:
  CollisionMotionValidator(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const collision::CollisionWorld> world);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const collision::CollisionWorld> world_;
};

/// \brief The goal set as OMPL GoalStates, in the set's order; tags (ik_index,
/// equivalent_index, rank) stay available by index.
class GoalSetStates : public ompl::base::GoalStates {
 public:
  GoalSetStates(const ompl::base::SpaceInformationPtr& si, goalsets::GoalSet goals);
  const goalsets::GoalSet& goalSet() const { return goals_; }
  /// \brief Index of the goal state equal to `state` (within 1e-9), or -1.
  int indexOf(const ompl::base::State* state) const;

 private:
  goalsets::GoalSet goals_;
};

/// \brief Everything a planner needs for one query.
struct Problem {
  std::shared_ptr<const collision::CollisionWorld> world;
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<GoalSetStates> goal;
};

/// \brief The SpaceInformation (validity checker, motion validator), and the ProblemDefinition
/// with the start state and the goal set. Throws InvalidArgument when the goal set is empty or
/// the start is invalid (naming why).
Problem makeProblem(std::shared_ptr<const collision::CollisionWorld> world,
                    const Configuration& start, const goalsets::GoalSet& goals);

}  // namespace multigoal::sampling
