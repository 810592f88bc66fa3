#include "multigoal/sampling/rrt_connect_star.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/plan.h"
#include "multigoal/sampling/planner_factory.h"
#include "multigoal/tasks/task.h"

namespace multigoal::sampling {
namespace {

using planners::Budget;
using planners::PlanResult;

// A run through the one road (the registry's planner, planners::plan), by name.
PlanResult plan(const Problem& problem, const std::string& planner, const Budget& budget,
                std::uint64_t seed, const std::vector<double>& checkpoints = {}) {
  return planners::plan(problem, planners::plannerId(planner), budget, seed, checkpoints);
}

struct Query {
  std::shared_ptr<collision::CollisionWorld> world;
  Configuration start;
  goalsets::GoalSet all;
};

// Query k with the planners' default checker (the sphere checker, FCL deciding near contact).
Query load(const tasks::Task& task, const tasks::TaskContext& context, std::size_t k) {
  Query q;
  q.world = std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task, context, k));
  q.world->setChecker(collision::CollisionWorld::Checker::kSpheres);
  q.start = task.queries[k].start;
  q.all = tasks::goalSet(task, context, k);
  return q;
}

class Planning : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    cubicle_ = std::make_unique<tasks::Task>(tasks::task("cubicle"));
    cubicle_context_ = std::make_unique<tasks::TaskContext>(tasks::loadContext(*cubicle_));
    vine_ = std::make_unique<tasks::Task>(tasks::task("vine"));
    vine_context_ = std::make_unique<tasks::TaskContext>(tasks::loadContext(*vine_));
  }
  static std::unique_ptr<tasks::Task> cubicle_, vine_;
  static std::unique_ptr<tasks::TaskContext> cubicle_context_, vine_context_;
};
std::unique_ptr<tasks::Task> Planning::cubicle_, Planning::vine_;
std::unique_ptr<tasks::TaskContext> Planning::cubicle_context_, Planning::vine_context_;

PlanResult run(const Query& q, std::size_t goals, std::uint64_t iterations, std::uint64_t seed,
               const std::string& planner = "RRTConnect*+S", bool random = false) {
  const goalsets::GoalSet set =
      random ? q.all.random(goals, seed, q.start) : q.all.closest(q.start, goals);
  const Problem problem = makeProblem(q.world, q.start, set);
  return plan(problem, planner, Budget::ofIterations(iterations), seed);
}

// RRTConnect* with `options` on `problem`, solved until its iteration budget ends.
std::unique_ptr<RRTConnectStar> solved(const Problem& problem,
                                       const RRTConnectStar::Options& options) {
  auto planner = std::make_unique<RRTConnectStar>(problem.si, options);
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  planner->solve(ompl::base::plannerNonTerminatingCondition());
  return planner;
}

// Every segment checked again with the bodies as they are (no padding) and 2 mm instead of
// 1 cm between checks: the planner's padded 1 cm checks guarantee this.
void expectDenselyValid(const Query& q, const PlanResult& r) {
  collision::CollisionWorld dense = *q.world;
  dense.setPadding(0.0);
  dense.setMotionResolution(0.002);
  ASSERT_GE(r.path.size(), 2u);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_TRUE(dense.isMotionValid(r.path[i - 1], r.path[i])) << "segment " << i;
  }
}

TEST_F(Planning, PathsStartAtTheStartEndExactlyAtAGoalAndAreValid) {
  const Query q = load(*cubicle_, *cubicle_context_, 0);
  const PlanResult r = run(q, 32, 1500, 3);
  ASSERT_EQ(r.status, PlanResult::Status::kSolved);
  EXPECT_EQ(r.path.front(), q.start);
  bool exact = false;
  for (const auto& g : q.all) exact = exact || g.q == r.path.back();
  EXPECT_TRUE(exact) << "ends exactly at a configuration of the goal set";
  EXPECT_EQ(r.goal.q, r.path.back());
  EXPECT_GE(r.goal.rank, 1);
  EXPECT_LE(r.goal.rank, 32);
  expectDenselyValid(q, r);
  double length = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i) length += (r.path[i] - r.path[i - 1]).norm();
  EXPECT_NEAR(r.length, length, 1e-12);
  // The anytime record: the best cost never increases and ends at the returned path.
  ASSERT_FALSE(r.progress.empty());
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_LE(r.progress[i].cost, r.progress[i - 1].cost);
    EXPECT_GE(r.progress[i].time, r.progress[i - 1].time);
  }
  EXPECT_NEAR(r.progress.back().cost, r.length, 1e-9);
}

TEST_F(Planning, IterationBudgetRunsAreBitIdenticalForASeed) {
  const Query q = load(*cubicle_, *cubicle_context_, 1);
  const PlanResult a = run(q, 32, 1000, 11), b = run(q, 32, 1000, 11), c = run(q, 32, 1000, 12);
  ASSERT_EQ(a.status, PlanResult::Status::kSolved);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.progress.size(), b.progress.size());
  for (std::size_t i = 0; i < a.progress.size(); ++i) {
    EXPECT_EQ(a.progress[i].cost, b.progress[i].cost);
    EXPECT_EQ(a.progress[i].rank, b.progress[i].rank);
  }
  EXPECT_NE(a.path, c.path) << "another seed, another path";
}

// The comparison's checkpoints: one run in slices is the same run as in one piece, and its
// best path at each checkpoint never gets longer.
TEST_F(Planning, ARunInSlicesIsTheSameRun) {
  const Query q = load(*cubicle_, *cubicle_context_, 1);
  const goalsets::GoalSet set = q.all.closest(q.start, 32);
  const PlanResult whole =
      plan(makeProblem(q.world, q.start, set), "RRTConnect*+S", Budget::ofIterations(1200), 5);
  const PlanResult sliced = plan(makeProblem(q.world, q.start, set), "RRTConnect*+S",
                                 Budget::ofIterations(1200), 5, {100, 300, 600});
  ASSERT_EQ(whole.status, PlanResult::Status::kSolved);
  EXPECT_EQ(sliced.path, whole.path);
  EXPECT_EQ(sliced.iterations, whole.iterations);
  ASSERT_EQ(sliced.snapshots.size(), 4u);
  EXPECT_EQ(sliced.snapshots.back().at, 1200.0);
  EXPECT_EQ(sliced.snapshots.back().path, whole.path);
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& snap : sliced.snapshots) {
    EXPECT_EQ(snap.iterations, static_cast<std::uint64_t>(snap.at));
    if (snap.path.empty()) {
      EXPECT_FALSE(std::isfinite(previous)) << "a path, once found, stays";
      continue;
    }
    double length = 0.0;
    for (std::size_t i = 1; i < snap.path.size(); ++i) {
      length += (snap.path[i] - snap.path[i - 1]).norm();
    }
    EXPECT_LE(length, previous + 1e-12);
    previous = length;
    EXPECT_EQ(snap.goal.q, snap.path.back());
  }
  // OMPL's planners resume too: RRTConnect's snapshots count its condition's evaluations.
  const PlanResult baseline =
      plan(makeProblem(q.world, q.start, set), "RRTConnect", Budget::ofIterations(3000), 5, {1000});
  ASSERT_EQ(baseline.snapshots.size(), 2u);
}

// OMPL's RRTConnect and the RRTConnect+S baselines repeat a run for a seed (their state
// samplers and the simplifier are seeded per planner), and another seed draws other samples.
TEST_F(Planning, OmplBaselinesRepeatARunForASeed) {
  const Query q = load(*cubicle_, *cubicle_context_, 12);
  for (const char* planner : {"RRTConnect", "RRTConnect+S", "MRRTConnect+S"}) {
    const PlanResult a = run(q, 8, 20000, 7, planner);
    const PlanResult b = run(q, 8, 20000, 7, planner);
    const PlanResult c = run(q, 8, 20000, 8, planner);
    ASSERT_EQ(a.status, PlanResult::Status::kSolved) << planner << ": " << a.reason;
    ASSERT_EQ(c.status, PlanResult::Status::kSolved) << planner << ": " << c.reason;
    EXPECT_EQ(a.path, b.path) << planner;
    EXPECT_EQ(a.length, b.length) << planner;
    EXPECT_NE(a.path, c.path) << planner;
  }
}

TEST_F(Planning, ThirtyTwoGoalsGiveShorterPathsThanOneOnAverage) {
  // Cubicle queries 0-3 and the first cut of the first two vines (from the home pose).
  std::vector<Query> queries;
  for (std::size_t k : {0u, 1u, 2u, 3u}) queries.push_back(load(*cubicle_, *cubicle_context_, k));
  int vines = 0;
  for (std::size_t k = 0; k < vine_->queries.size() && vines < 2; ++k) {
    if (k == 0 || vine_->queries[k].scene != vine_->queries[k - 1].scene) {
      queries.push_back(load(*vine_, *vine_context_, k));
      ++vines;
    }
  }
  double one = 0.0, many = 0.0;
  int solved_one = 0, solved_many = 0, both = 0;
  for (const auto& q : queries) {
    // Random selection, as in the paper's first experiment: the 32 goals drawn with a seed
    // begin with the single goal drawn with it.
    const PlanResult r1 = run(q, 1, 1500, 5, "RRTConnect*+S", true);
    const PlanResult r32 = run(q, 32, 1500, 5, "RRTConnect*+S", true);
    const bool s1 = r1.status == PlanResult::Status::kSolved;
    const bool s32 = r32.status == PlanResult::Status::kSolved;
    solved_one += s1 ? 1 : 0;
    solved_many += s32 ? 1 : 0;
    if (s1 && s32) {  // lengths compared where both solved
      one += r1.length;
      many += r32.length;
      ++both;
    }
  }
  std::printf(
      "queries solved: %d with 1 goal, %d with 32; where both solved (%d): mean %.3f rad "
      "with 1 goal, %.3f rad with 32\n",
      solved_one, solved_many, both, both ? one / both : 0.0, both ? many / both : 0.0);
  ASSERT_GE(both, 3);
  EXPECT_GE(solved_many, solved_one) << "more goals never solve fewer of these queries";
  EXPECT_LE(many / both, one / both) << "32 goals: no longer on average than 1";
}

double lengthOf(const std::vector<Configuration>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

// False when another goal of the set, one that would make the path shorter, is directly
// connectable from one of its vertices: the straight motion from the vertex to that goal is
// valid and the path's length up to the vertex plus that motion is shorter than the path, by
// more than 1e-6 rad. (Straight motions to the goal the path already ends at are left out:
// 30 of the 80 flat runs here could still be short-cut towards their own goal, by 0.6% at
// most; that is the short-cutter's resolution, not a stall on a goal.)
bool nonStall(const collision::CollisionWorld& world, const std::vector<Configuration>& path,
              const goalsets::GoalSet& set) {
  const double length = lengthOf(path);
  double along = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) along += (path[i] - path[i - 1]).norm();
    for (std::size_t g = 0; g < set.size(); ++g) {
      const double via = along + (set[g].q - path[i]).norm();
      if (set[g].q == path.back()) continue;  // the goal it ends at: short-cutting's business
      if (via < length - 1e-6 && world.isMotionValid(path[i], set[g].q)) return false;
    }
  }
  return true;
}

// The goal set must pay during planning, not only in the end: with the closest N
// collision-free goal configurations at the same iteration budget, 32 goals give paths no
// longer on average than the closest goal alone, and all goals no longer than 32 (paired over
// queries and seeds where both solved, within 2%), and solve at least 90% as many of the runs
// (effort spread over more goals reaches a hard goal later: on the vine all 80 goals solved
// 14 of 20 runs, 32 goals 15). Ten queries spread over each task, two seeds, 20,000
// iterations. And no run with its best path unchanged over the second half of the budget ends
// while a better goal is directly connectable from that path (nonStall).
TEST_F(Planning, MoreClosestGoalsNeverMakePathsLongerAtTheSameBudget) {
  for (const bool vine : {false, true}) {
    const tasks::Task& task = vine ? *vine_ : *cubicle_;
    const tasks::TaskContext& context = vine ? *vine_context_ : *cubicle_context_;
    const std::size_t budget = 20000;
    // lengths[n][i]: N = 1, 32, all for run i (query, seed); 0 when unsolved.
    std::vector<double> lengths[3];
    int stalls = 0;  // runs flat over the second half while a better goal was connectable
    for (std::size_t i = 0; i < 10; ++i) {
      const std::size_t k = i * task.queries.size() / 10;
      const Query q = load(task, context, k);
      std::vector<goalsets::GoalConfiguration> pool;
      for (const auto& g : q.all) {
        if (q.world->isValid(g.q)) pool.push_back(g);
      }
      const goalsets::GoalSet free(pool, q.all.flangePoses());
      for (std::uint64_t seed : {1u, 2u}) {
        const std::size_t counts[3] = {1, 32, free.size()};
        for (int n = 0; n < 3; ++n) {
          const goalsets::GoalSet set = free.closest(q.start, counts[n]);
          const Problem problem = makeProblem(q.world, q.start, set);
          const std::vector<double> halves = {budget / 2.0, static_cast<double>(budget)};
          const PlanResult r =
              plan(problem, "RRTConnect*+S", Budget::ofIterations(budget), seed, halves);
          const bool solved = r.status == PlanResult::Status::kSolved;
          lengths[n].push_back(solved ? r.length : 0.0);
          if (solved && !r.snapshots.front().path.empty() &&
              lengthOf(r.snapshots.front().path) <= r.length) {
            stalls += nonStall(*q.world, r.path, set) ? 0 : 1;
          }
        }
      }
    }
    auto compare = [&](int more, int fewer, const char* what) {
      double sum_more = 0.0, sum_fewer = 0.0;
      int pairs = 0, solved_more = 0, solved_fewer = 0;
      for (std::size_t i = 0; i < lengths[0].size(); ++i) {
        solved_more += lengths[more][i] > 0.0 ? 1 : 0;
        solved_fewer += lengths[fewer][i] > 0.0 ? 1 : 0;
        if (lengths[more][i] > 0.0 && lengths[fewer][i] > 0.0) {
          sum_more += lengths[more][i];
          sum_fewer += lengths[fewer][i];
          ++pairs;
        }
      }
      std::printf("%s, %s: solved %d vs %d; over %d pairs mean %.3f vs %.3f rad\n",
                  task.name.c_str(), what, solved_more, solved_fewer, pairs, sum_more / pairs,
                  sum_fewer / pairs);
      EXPECT_GE(solved_more, 0.9 * solved_fewer) << task.name << " " << what;
      ASSERT_GE(pairs, 6) << task.name << " " << what;
      EXPECT_LE(sum_more, 1.02 * sum_fewer) << task.name << " " << what;
    };
    compare(1, 0, "32 closest vs the closest");
    compare(2, 1, "all vs 32 closest");
    EXPECT_EQ(stalls, 0) << task.name;
  }
}

TEST_F(Planning, EveryPlannerOfTheFactoryRunsOnTheSameGoalSet) {
  ompl::RNG::setSeed(7);
  // The cubicle robot with the shelf removed: every planner should connect.
  const Query shelf = load(*cubicle_, *cubicle_context_, 0);
  Query q = shelf;
  q.world = std::make_shared<collision::CollisionWorld>(
      cubicle_context_->model, cubicle_context_->geometry, collision::Scene{},
      cubicle_context_->limits);
  for (const auto& name : plannerNames()) {
    // 5,000 validity checks, where RRT* needs over 1,000 for its first path here. MRRTConnect+S
    // repeats whole RRTConnect+S runs until its budget ends, and 1,000 checks hold its first:
    // at 5,000 it took over half of this test's time (8 of 15 s; 120 of 198 s instrumented).
    const PlanResult r = run(q, 32, name == "MRRTConnect+S" ? 1000 : 5000, 1, name);
    EXPECT_EQ(r.planner, name);
    ASSERT_EQ(r.status, PlanResult::Status::kSolved) << name;
    expectDenselyValid(q, r);
    EXPECT_GE(r.goal.rank, 1) << name;
  }
  EXPECT_THROW(makePlanner("RRT#", nullptr, 1), InvalidArgument);
}

}  // namespace
}  // namespace multigoal::sampling

namespace multigoal::sampling {
namespace {

// The trees reach OMPL's PlannerData: one start vertex, a goal vertex per valid goal
// configuration, every other vertex with one edge to its parent; exporting twice gives the
// same graph on the same states.
TEST_F(Planning, ExportsBothTreesAsPlannerData) {
  const Query q = load(*cubicle_, *cubicle_context_, 12);
  const goalsets::GoalSet goals = q.all.closest(q.start, 8);
  std::size_t valid_goals = 0;
  for (const auto& g : goals) valid_goals += q.world->isValid(g.q) ? 1u : 0u;
  const Problem problem = makeProblem(q.world, q.start, goals);
  RRTConnectStar::Options options;
  options.max_iterations = 1500;
  const auto planner = solved(problem, options);
  ompl::base::PlannerData data(problem.si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), valid_goals);
  const auto stats = planner->statistics();  // the trees' sizes by the planner's own count
  EXPECT_EQ(data.numVertices(), stats.start_vertices + stats.goal_vertices);
  EXPECT_GT(stats.start_vertices, 10u);
  EXPECT_EQ(data.numEdges(), data.numVertices() - 1 - valid_goals);
  std::size_t start_tree = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    const int tag = data.getVertex(i).getTag();
    ASSERT_TRUE(tag == 1 || tag == 2);
    start_tree += tag == 1 ? 1u : 0u;
  }
  EXPECT_EQ(start_tree, stats.start_vertices);
  EXPECT_EQ(toConfiguration(data.getStartVertex(0).getState()), q.start);
  ompl::base::PlannerData again(problem.si);
  planner->getPlannerData(again);
  EXPECT_EQ(again.numVertices(), data.numVertices());
  EXPECT_EQ(again.numEdges(), data.numEdges());
  EXPECT_EQ(again.getStartVertex(0).getState(), data.getStartVertex(0).getState());
}

// A tree holds each configuration once, and no path has a zero-length step. The short-cut
// paths the planner inserts into its start tree keep vertices of the paths they came from and
// end at their goal, which the goal side's connect then reaches again: before the planner
// reused the vertex there, these were copies, ties in every nearest-neighbour query that
// GNAT broke by pivots from OMPL's global generator, and repeated runs in one process
// differed (in 2 of 40, by a repeated goal at the path's end).
TEST_F(Planning, EachTreeHoldsAConfigurationOnceAndPathsHaveNoZeroSteps) {
  for (const auto* t : {cubicle_.get(), vine_.get()}) {
    const auto& context = t == cubicle_.get() ? *cubicle_context_ : *vine_context_;
    for (std::size_t k : {std::size_t{3}, std::size_t{12}}) {
      const Query q = load(*t, context, k);
      const Problem problem = makeProblem(q.world, q.start, q.all.closest(q.start, 8));
      RRTConnectStar::Options options;
      options.max_iterations = 3000;
      options.seed = 1;
      const auto planner = solved(problem, options);
      const std::string where = t->name + " query " + std::to_string(k);
      ASSERT_GT(planner->statistics().best_shortcuts, 0u) << where;
      ompl::base::PlannerData data(problem.si);
      planner->getPlannerData(data);
      // Per tree, its configurations in lexicographic order: a copy would be a neighbour.
      for (const int tag : {1, 2}) {
        std::vector<Configuration> qs;
        for (unsigned i = 0; i < data.numVertices(); ++i) {
          if (data.getVertex(i).getTag() == tag) {
            qs.push_back(toConfiguration(data.getVertex(i).getState()));
          }
        }
        ASSERT_GT(qs.size(), 10u) << where;
        std::sort(qs.begin(), qs.end(), [](const Configuration& a, const Configuration& b) {
          return std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(),
                                              b.data() + b.size());
        });
        std::size_t copies = 0;
        for (std::size_t i = 1; i < qs.size(); ++i) copies += qs[i] == qs[i - 1] ? 1u : 0u;
        EXPECT_EQ(copies, 0u) << where << ", tree " << tag << " of " << qs.size() << " vertices";
      }
      ASSERT_TRUE(problem.pdef->hasExactSolution()) << where;
      const auto& states =
          problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
      for (std::size_t i = 1; i < states.size(); ++i) {
        EXPECT_GT((toConfiguration(states[i]) - toConfiguration(states[i - 1])).norm(), 1e-12)
            << where << ", step " << i;
      }
    }
  }
}

// A goal set may hold one configuration twice (two IK branches meet at a singularity, or a
// caller repeats a goal): the planner plants one root there, the first one's, so the run is
// the run without the copy, vertex for vertex. Two roots there would tie in every
// nearest-neighbour query.
TEST_F(Planning, AGoalConfigurationGivenTwiceIsOneRoot) {
  const Query q = load(*cubicle_, *cubicle_context_, 12);
  const goalsets::GoalSet eight = q.all.closest(q.start, 8);
  std::size_t valid_goals = 0;
  for (const auto& g : eight) valid_goals += q.world->isValid(g.q) ? 1u : 0u;
  struct Run {
    Path path;
    std::size_t goal_vertices = 0;
    std::size_t vertices = 0;
    int goal = -1;
  };
  const auto solve = [&](const goalsets::GoalSet& goals) {
    const Problem problem = makeProblem(q.world, q.start, goals);
    RRTConnectStar::Options options;
    options.max_iterations = 2000;
    options.seed = 2;
    const auto planner = solved(problem, options);
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    Run run;
    run.goal_vertices = data.numGoalVertices();
    run.vertices = data.numVertices();
    run.goal = planner->bestGoal();
    if (problem.pdef->hasExactSolution()) {
      run.path = toPath(
          problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates());
    }
    return run;
  };
  const Run once = solve(eight);
  ASSERT_GE(once.goal, 0);
  ASSERT_GE(once.path.size(), 2u);
  // The same eight with a copy of the goal that run reached after them, at index 8.
  std::vector<goalsets::GoalConfiguration> listed(eight.begin(), eight.end());
  listed.push_back(eight[static_cast<std::size_t>(once.goal)]);
  const Run twice = solve(goalsets::GoalSet(listed, eight.flangePoses()));
  EXPECT_EQ(once.goal_vertices, valid_goals);
  EXPECT_EQ(twice.goal_vertices, valid_goals);
  EXPECT_EQ(twice.path, once.path);
  EXPECT_EQ(twice.vertices, once.vertices);
  EXPECT_EQ(twice.goal, once.goal) << "the first copy is the goal reached";
}

// A caller's path joins the trees: before the first solve() there are none; a path that does
// not run from the start to a valid goal of the problem, or through an obstacle, is refused;
// a shorter path becomes the best at once (and the problem's solution), and the run goes on
// from it, never longer.
TEST_F(Planning, TakesACallersPathAndGoesOnFromIt) {
  const Query q = load(*cubicle_, *cubicle_context_, 12);
  const goalsets::GoalSet goals = q.all.closest(q.start, 8);
  const Problem problem = makeProblem(q.world, q.start, goals);
  const auto solveFor = [&](RRTConnectStar& p, std::uint64_t iterations) {
    p.setMaxIterations(p.iterations() + iterations);
    p.solve(ompl::base::plannerNonTerminatingCondition());
  };
  // The shorter path: a longer run's, with another seed.
  RRTConnectStar::Options options;
  options.seed = 2;
  RRTConnectStar longer(problem.si, options);
  longer.setProblemDefinition(problem.pdef);
  longer.setup();
  solveFor(longer, 6000);
  ASSERT_TRUE(problem.pdef->hasExactSolution());
  const Path shorter =
      toPath(problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates());
  problem.pdef->clearSolutionPaths();

  options.seed = 1;
  RRTConnectStar planner(problem.si, options);
  planner.setProblemDefinition(problem.pdef);
  planner.setup();
  EXPECT_FALSE(planner.addPath(shorter)) << "no trees yet";
  solveFor(planner, 300);
  const double own = planner.bestCost();
  const RRTConnectStar::Statistics before = planner.statistics();
  // Shorter by more than the improvement threshold (1%), so that the next solve() short-cuts it.
  ASSERT_LT(kinematics::pathLength(shorter), 0.98 * own) << "the fixture needs a shorter path";
  Path off_start = shorter, off_goal = shorter, not_a_number = shorter;
  off_start.front()[0] += 1e-3;
  off_goal.back()[0] += 1e-3;
  not_a_number.front()[0] = std::nan("");
  EXPECT_FALSE(planner.addPath(off_start));
  EXPECT_FALSE(planner.addPath(off_goal));
  EXPECT_FALSE(planner.addPath(not_a_number));
  EXPECT_FALSE(planner.addPath({q.start}));
  // The straight motion to the path's goal is blocked: refused, and again below once the
  // start tree has a vertex at that goal (as the planner's own short-cut paths leave theirs).
  const Path through = {q.start, shorter.back()};
  ASSERT_FALSE(q.world->isMotionValid(through.front(), through.back()));
  EXPECT_FALSE(planner.addPath(through));
  EXPECT_EQ(planner.bestCost(), own);
  EXPECT_EQ(planner.statistics().start_vertices, before.start_vertices) << "nothing added";

  ASSERT_TRUE(planner.addPath(shorter));
  EXPECT_FALSE(planner.addPath(through));
  EXPECT_LE(planner.bestCost(), kinematics::pathLength(shorter) + 1e-9);
  const auto& states =
      problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
  EXPECT_EQ(toConfiguration(states.back()), shorter.back());
  EXPECT_EQ(planner.bestGoal(), longer.bestGoal());
  const double handed = planner.bestCost();
  const auto shortcuts = planner.statistics().best_shortcuts;
  solveFor(planner, 300);
  EXPECT_LE(planner.bestCost(), handed);
  EXPECT_GT(planner.statistics().best_shortcuts, shortcuts) << "the handed path is short-cut";
}

}  // namespace
}  // namespace multigoal::sampling
