#include "multigoal/sampling/ompl_adapters.h"

#include "multigoal/core/errors.h"

namespace multigoal::sampling {
namespace ob = ompl::base;

std::shared_ptr<ob::RealVectorStateSpace> makeStateSpace(const goalsets::JointLimits& limits) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(kinematics::kNumJoints);
  ob::RealVectorBounds bounds(kinematics::kNumJoints);
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    bounds.setLow(static_cast<unsigned>(i), limits.lower[i]);
    bounds.setHigh(static_cast<unsigned>(i), limits.upper[i]);
  }
  space->setBounds(bounds);
  return space;
}

Configuration toConfiguration(const ob::State* state) {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  Configuration q;
  for (int i = 0; i < kinematics::kNumJoints; ++i) q[i] = v->values[i];
  return q;
}

void fromConfiguration(const Configuration& q, ob::State* state) {
  auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < kinematics::kNumJoints; ++i) v->values[i] = q[i];
}

namespace {

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

void reportIntermediateSolution(const ob::Planner& planner, const ob::ProblemDefinition& pdef,
                                const ompl::geometric::PathGeometric& path, double cost) {
  reportIntermediateSolution(planner, pdef.getIntermediateSolutionCallback(), path, cost);
}

void reportIntermediateSolution(const ob::Planner& planner,
                                const ob::ReportIntermediateSolutionFn& callback,
                                const ompl::geometric::PathGeometric& path, double cost) {
  if (!callback) return;
  std::vector<const ob::State*> states;
  for (unsigned int i = 0; i < path.getStateCount(); ++i) states.push_back(path.getState(i));
  callback(&planner, states, ob::Cost(cost));
}

void seedStateSamplers(const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  auto allocated = std::make_shared<std::uint64_t>(0);
  si->getStateSpace()->setStateSamplerAllocator([seed, allocated](const ob::StateSpace* space) {
    return std::make_shared<SeededSampler>(space, omplSeed(seed, (*allocated)++));
  });
}

std::shared_ptr<ompl::geometric::PathGeometric> geometricPath(const ob::SpaceInformationPtr& si,
                                                              const Path& path) {
  auto out = std::make_shared<ompl::geometric::PathGeometric>(si);
  ob::State* s = si->allocState();
  for (const auto& q : path) {
    fromConfiguration(q, s);
    out->append(s);  // copies the state
  }
  si->freeState(s);
  return out;
}

CollisionValidityChecker::CollisionValidityChecker(
    const ob::SpaceInformationPtr& si, std::shared_ptr<const collision::CollisionWorld> world)
    : ob::StateValidityChecker(si), world_(std::move(world)) {}

bool CollisionValidityChecker::isValid(const ob::State* state) const {
  return world_->isValid(toConfiguration(state));
}

CollisionMotionValidator::CollisionMotionValidator(
    const ob::SpaceInformationPtr& si, std::shared_ptr<const collision::CollisionWorld> world)
    : ob::MotionValidator(si), world_(std::move(world)) {}

bool CollisionMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool valid = world_->isMotionValid(toConfiguration(s1), toConfiguration(s2));
  if (valid) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return valid;
}

bool CollisionMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  const Configuration a = toConfiguration(s1);
  const Configuration b = toConfiguration(s2);
  const int steps = world_->motionSteps(a, b);
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!world_->isValid(a + t * (b - a))) {
      const double last = static_cast<double>(k - 1) / steps;
      if (last_valid.first != nullptr) fromConfiguration(a + last * (b - a), last_valid.first);
      last_valid.second = last;
      ++invalid_;
      return false;
    }
  }
  ++valid_;
  return true;
}

GoalSetStates::GoalSetStates(const ob::SpaceInformationPtr& si, goalsets::GoalSet goals)
    : ob::GoalStates(si), goals_(std::move(goals)) {
  ob::State* state = si->allocState();
  for (const auto& g : goals_) {
    fromConfiguration(g.q, state);
    addState(state);
  }
  si->freeState(state);
}

int GoalSetStates::indexOf(const ob::State* state) const {
  const Configuration q = toConfiguration(state);
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    if ((goals_[i].q - q).norm() < 1e-9) return static_cast<int>(i);
  }
  return -1;
}

Problem makeProblem(std::shared_ptr<const collision::CollisionWorld> world,
                    const Configuration& start, const goalsets::GoalSet& goals) {
  if (goals.empty()) throw InvalidArgument("the goal set is empty");
  if (const std::string why = collision::startProblem(*world, start); !why.empty()) {
    throw InvalidArgument(why);
  }
  Problem p;
  p.world = world;
  p.si = std::make_shared<ob::SpaceInformation>(makeStateSpace(world->limits()));
  p.si->setStateValidityChecker(std::make_shared<CollisionValidityChecker>(p.si, world));
  p.si->setMotionValidator(std::make_shared<CollisionMotionValidator>(p.si, world));
  p.si->setup();
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  ob::State* s = p.si->allocState();
  fromConfiguration(start, s);
  p.pdef->addStartState(s);
  p.si->freeState(s);
  p.goal = std::make_shared<GoalSetStates>(p.si, goals);
  p.pdef->setGoal(p.goal);
  return p;
}

}  // namespace multigoal::sampling
