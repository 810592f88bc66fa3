// How RRTConnect*+S spends its iterations on a goal set: for each query, N closest (or random)
// collision-free goal configurations, an iteration budget read at checkpoints, the best length,
// the goal rank, the lower bound (straight line to the nearest goal of the selection) and the
// planner's counters. A tool for explaining and comparing planner changes, not a test.
//
//   build/benchmarks/bench_convergence [--task cubicle|vine] [--queries 0,10,50 | --spread 10]
//       [--goals 1,32,all] [--select closest|random] [--iterations 20000]
//       [--checkpoints 1000,5000] [--seeds 1] [--planner RRTConnect*+S] [--stats]
//
// One line per run: task,query,select,N,seed,lower_bound,then length@checkpoint... ,rank,
// iterations, seconds; with --stats the counters follow on a second line.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "multigoal/core/stopwatch.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/rrt_connect_star.h"
#include "multigoal/tasks/task.h"

namespace {
using namespace multigoal;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string task_name = "cubicle", queries_arg, goals_arg = "1,32,all", select = "closest";
  std::string checkpoints_arg, seeds_arg = "1", planner_name = "RRTConnect*+S";
  std::uint64_t iterations = 20000;
  int spread = 10;
  bool stats = false;
  std::string options_arg;
  bool fcl = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto next = [&] { return i + 1 < args.size() ? args[++i] : std::string(); };
    if (args[i] == "--task") task_name = next();
    if (args[i] == "--queries") queries_arg = next();
    if (args[i] == "--spread") spread = std::stoi(next());
    if (args[i] == "--goals") goals_arg = next();
    if (args[i] == "--select") select = next();
    if (args[i] == "--iterations") iterations = std::stoull(next());
    if (args[i] == "--checkpoints") checkpoints_arg = next();
    if (args[i] == "--seeds") seeds_arg = next();
    if (args[i] == "--planner") planner_name = next();
    if (args[i] == "--stats") stats = true;
    if (args[i] == "--options") options_arg = next();
    if (args[i] == "--fcl") fcl = true;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  const tasks::Task task = tasks::task(task_name);
  const tasks::TaskContext context = tasks::loadContext(task);
  std::vector<std::size_t> queries;
  if (!queries_arg.empty()) {
    for (const auto& q : split(queries_arg, ',')) queries.push_back(std::stoul(q));
  } else {
    for (int i = 0; i < spread; ++i) {
      queries.push_back(static_cast<std::size_t>(i) * task.queries.size() /
                        static_cast<std::size_t>(spread));
    }
  }
  std::vector<std::uint64_t> checkpoints;
  for (const auto& c : split(checkpoints_arg, ',')) {
    if (!c.empty() && std::stoull(c) < iterations) checkpoints.push_back(std::stoull(c));
  }
  checkpoints.push_back(iterations);

  for (std::size_t k : queries) {
    for (const auto& goals_text : split(goals_arg, ',')) {
      for (const auto& seed_text : split(seeds_arg, ',')) {
        // The query as `multigoal plan` and a sweep's run prepare it (goals and seed alike).
        planners::GoalChoice choice;
        choice.select = *goalsets::parseSelection(select);
        choice.count = *goalsets::GoalCount::parse(goals_text);
        choice.seed = std::stoull(seed_text);
        const planners::PreparedQuery query =
            planners::prepareQuery(task, context, k, choice,
                                   fcl ? collision::CollisionWorld::Checker::kFcl
                                       : collision::CollisionWorld::Checker::kSpheres);
        const auto& start = query.start;
        const goalsets::GoalSet& goals = query.goals;
        const std::uint64_t seed = choice.seed;
        double bound = 1e300;
        for (const auto& g : goals) bound = std::min(bound, (g.q - start).norm());
        const sampling::Problem problem = sampling::makeProblem(query.world, start, goals);
        ompl::base::PlannerPtr planner;
        if (options_arg.empty()) {
          planners::PlannerSettings settings;
          settings.seed = query.seed;
          planner = planners::makePlanner(
              planners::plannerId(planner_name, planners::Family::kSampling), problem.si, settings);
        } else {
          // name=value,... over RRTConnect*+S's own options: an ablation of the planner's
          // internals, which the registry does not expose.
          sampling::RRTConnectStar::Options o;
          o.seed = query.seed;
          for (const auto& kv : split(options_arg, ',')) {
            const auto eq = kv.find('=');
            const std::string key = kv.substr(0, eq);
            const double v = std::stod(kv.substr(eq + 1));
            if (key == "shortcut_each_goal") o.shortcut_each_goal = v != 0.0;
            if (key == "allocate_goals") o.allocate_goals = v != 0.0;
            if (key == "informed") o.informed = v != 0.0;
            if (key == "range") o.range = v;
            if (key == "shortcut_iterations") o.shortcut_iterations = static_cast<int>(v);
          }
          planner = std::make_shared<sampling::RRTConnectStar>(problem.si, o);
        }
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        auto* ours = dynamic_cast<sampling::RRTConnectStar*>(planner.get());
        if (ours == nullptr) {
          std::fprintf(stderr, "bench_convergence: '%s' is not RRTConnect*\n",
                       planner_name.c_str());
          return 2;
        }
        std::printf("%s,%zu,%s,%s,%llu,%.3f", task_name.c_str(), k, select.c_str(),
                    goals_text.c_str(), static_cast<unsigned long long>(seed), bound);
        const Stopwatch clock;
        for (std::uint64_t c : checkpoints) {
          ours->setMaxIterations(c);
          planner->solve(ompl::base::plannerNonTerminatingCondition());
          const double cost = ours->bestCost();
          if (std::isfinite(cost)) {
            std::printf(",%.3f", cost);
          } else {
            std::printf(",-");
          }
        }
        const double seconds = clock.seconds();
        const int g = ours->bestGoal();
        std::printf(",rank=%d,it=%llu,%.2fs\n", g < 0 ? 0 : goals[static_cast<std::size_t>(g)].rank,
                    static_cast<unsigned long long>(ours->iterations()), seconds);
        if (stats) {
          const auto s = ours->statistics();
          std::ostringstream line;
          line << "  samples " << s.samples << " informed_rej " << s.informed_rejected
               << " heur_rej " << s.heuristic_rejected << " invalid " << s.state_invalid
               << " no_parent " << s.no_parent << " pruned " << s.pruned << " V_start "
               << s.start_vertices << " V_goal " << s.goal_vertices << " connect " << s.connections
               << "/" << s.connect_attempts << " shortcuts " << s.shortcuts_accepted << "/"
               << s.shortcuts_tried << " rewires " << s.rewires << " motions " << s.motion_checks
               << " best_sc " << s.best_shortcuts << " goal_sc " << s.goal_shortcuts << " goal_ext "
               << s.goal_extensions << "\n  goal-root vertices:";
          for (auto v : s.goal_root_vertices) line << ' ' << v;
          std::printf("%s\n", line.str().c_str());
        }
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
