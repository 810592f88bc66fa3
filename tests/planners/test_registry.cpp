#include "multigoal/planners/registry.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <set>

#include "multigoal/core/errors.h"
#include "multigoal/tasks/task.h"

namespace multigoal::planners {
namespace {

ompl::base::SpaceInformationPtr space() {
  auto s = std::make_shared<ompl::base::RealVectorStateSpace>(6);
  s->setBounds(-6.3, 6.3);
  auto si = std::make_shared<ompl::base::SpaceInformation>(s);
  si->setStateValidityChecker([](const ompl::base::State*) { return true; });
  si->setup();
  return si;
}

// Every name reads back to itself, names are distinct, and the planner made from a name
// carries it: a runs file, a summary.json and an OMPL log spell a planner the same way.
TEST(Registry, EveryNameRoundTripsAndNamesItsPlanner) {
  const auto names = plannerNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // 11 sampling planners; the optimiser: 4 backends x 2 modes, less Ceres' continuous mode;
  // the hybrid one per optimiser.
  EXPECT_EQ(plannerNames(Family::kSampling).size(), 11u);
  EXPECT_EQ(plannerNames(Family::kOptimiser).size(), 7u);
  EXPECT_EQ(plannerNames(Family::kHybrid).size(), 7u);
  EXPECT_EQ(names.size(), 25u);
  PlannerSettings settings;
  settings.budget = Budget::ofSeconds(1.0);  // the hybrid splits a budget
  const tasks::Task cubicle = tasks::task("cubicle");
  settings.world = std::make_shared<collision::CollisionWorld>(
      tasks::collisionWorld(cubicle, tasks::loadContext(cubicle), 0));
  const auto si = space();
  for (const auto& name : names) {
    const auto id = parsePlanner(name);
    ASSERT_TRUE(id) << name;
    EXPECT_EQ(id->name, name);
    EXPECT_EQ(makePlanner(*id, si, settings)->getName(), name);
  }
}

// RRTConnect* declares its settings as OMPL parameters (Benchmark logs them), and every
// planner with a range extends by the same 0.5 rad.
TEST(Registry, SettingsAreOmplParameters) {
  PlannerSettings settings;
  settings.seed = 7;
  settings.budget = Budget::ofIterations(300);
  const auto si = space();
  const auto ours = makePlanner(plannerId("RRTConnect*"), si, settings);
  std::string value;
  for (const auto& [param, expected] :
       std::vector<std::pair<std::string, std::string>>{{"range", "0.5"},
                                                        {"shortcut", "0"},
                                                        {"seed", "7"},
                                                        {"max_iterations", "300"},
                                                        {"shortcut_iterations", "100"}}) {
    ASSERT_TRUE(ours->params().getParam(param, value)) << param;
    EXPECT_EQ(std::stod(value), std::stod(expected)) << param;
  }
  ASSERT_TRUE(makePlanner(plannerId("RRT*"), si, settings)->params().getParam("range", value));
  EXPECT_EQ(std::stod(value), 0.5);
}

TEST(Registry, OptimiserSpellingsAndCapabilities) {
  using optimisation::Backend;
  using optimisation::GoalMode;
  EXPECT_EQ(optimiserName(GoalMode::kDiscrete, Backend::kIpopt), "optimiser-discrete");
  EXPECT_EQ(optimiserName(GoalMode::kContinuous, Backend::kNloptAuglag),
            "optimiser-continuous-nlopt-auglag");
  EXPECT_EQ(optimiserName(GoalMode::kDiscrete, Backend::kCeres), "optimiser-discrete-ceres");
  EXPECT_THROW(optimiserName(GoalMode::kContinuous, Backend::kCeres), InvalidArgument);
  const auto id = parsePlanner("optimiser-continuous-nlopt");
  ASSERT_TRUE(id);
  EXPECT_EQ(id->family, Family::kOptimiser);
  EXPECT_EQ(id->mode, GoalMode::kContinuous);
  EXPECT_EQ(id->backend, Backend::kNloptSlsqp);
  // One spelling only: Ipopt's is without the backend; no name for what a backend cannot do.
  EXPECT_FALSE(parsePlanner("optimiser-discrete-ipopt"));
  EXPECT_FALSE(parsePlanner("optimiser-continuous-ceres"));
  EXPECT_FALSE(parsePlanner("optimiser"));
  EXPECT_EQ(hybridName(GoalMode::kDiscrete, Backend::kIpopt), "hybrid-discrete");
  const auto hybrid = parsePlanner("hybrid-continuous-nlopt-auglag");
  ASSERT_TRUE(hybrid);
  EXPECT_EQ(hybrid->family, Family::kHybrid);
  EXPECT_EQ(hybrid->mode, GoalMode::kContinuous);
  EXPECT_EQ(hybrid->backend, Backend::kNloptAuglag);
  EXPECT_FALSE(parsePlanner("hybrid-continuous-ceres"));
  EXPECT_FALSE(parsePlanner("hybrid"));
}

TEST(Registry, UnknownNamesListTheFamilyAsked) {
  try {
    plannerId("optimiser-discrete", Family::kSampling);
    FAIL() << "a sampling planner was expected";
  } catch (const InvalidArgument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("unknown planner 'optimiser-discrete' (known: RRTConnect*+S, ", 0), 0u) << m;
    EXPECT_EQ(m.find("optimiser-"), m.find("optimiser-discrete'")) << m;
  }
  try {
    plannerId("RRT#");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("LBTRRT, optimiser-discrete, optimiser-continuous, "), std::string::npos) << m;
  }
  // The optimiser needs the world its distances are computed in.
  EXPECT_THROW(makePlanner(plannerId("optimiser-discrete"), space(), {}), InvalidArgument);
}

}  // namespace
}  // namespace multigoal::planners
