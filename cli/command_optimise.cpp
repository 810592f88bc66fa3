#include <charconv>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/task.h"
#include "multigoal/tasks/task_digest.h"
#include "multigoal/trajectory/path_csv.h"

namespace multigoal::cli {
namespace {}  // namespace

Command addOptimiseCommand(CLI::App& app) {
  struct Options {
    std::string task;
    std::string query = "0";
    std::string backend = "ipopt";
    std::string mode = "discrete";
    std::string goals = "32";
    std::string select = "closest";
    std::string seed = "1";
    std::string out;
    bool view = false;
    std::string time = "inf";
    bool constraints = false;
    bool exact = false;
    std::string checker = "spheres";
    SingleQuery single;  // optimising without a task file: one query built from these
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "optimise", "Goal-set trajectory optimisation of one query (multi-start over the goals)");
  cmd->add_option("--task", opt->task,
                  "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                  "--start and --goal-pose");
  addSingleQueryOptions(*cmd, opt->single);
  cmd->add_option("--query", opt->query, "Query index")->capture_default_str();
  cmd->add_option("--backend", opt->backend, "ipopt | nlopt | nlopt-auglag | ceres")
      ->capture_default_str();
  cmd->add_option("--mode", opt->mode, "discrete | continuous")->capture_default_str();
  cmd->add_option("--goals", opt->goals, "Number of goal configurations N, or 'all'")
      ->capture_default_str();
  cmd->add_option("--select", opt->select, "closest | random")->capture_default_str();
  cmd->add_option("--seed", opt->seed,
                  "Seed of the random goal selection and the random via starts")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Directory for path.csv and summary.json")->required();
  cmd->add_flag("--view", opt->view, "Also write view.html there: the 3D page of the run");
  cmd->add_option("--time", opt->time, "Budget for all starts (s): no start begins after it")
      ->capture_default_str();
  cmd->add_flag("--constraints", opt->constraints,
                "Clearance and segment-length constraints (default: the penalty form only)");
  cmd->add_flag("--exact-distances", opt->exact,
                "FCL's exact body distances instead of the scene's distance field");
  cmd->add_option("--checker", opt->checker,
                  "Checker of the result: spheres (SIMD, conservative) | fcl (exact)")
      ->capture_default_str();

  return [opt](std::ostream& out) {
    const tasks::Task task = taskOrQuery(opt->task, opt->single);
    const std::size_t q = parseQueryIndex(opt->query, task.queries.size(), "--query");
    const auto backend = optimisation::parseBackend(opt->backend);
    if (!backend) {
      throw UsageError("--backend: '" + opt->backend +
                       "' is not one of ipopt, nlopt, nlopt-auglag, ceres");
    }
    const auto mode = optimisation::parseGoalMode(opt->mode);
    if (!mode) throw UsageError("--mode: '" + opt->mode + "' is not one of discrete, continuous");
    if (const std::string why = optimisation::unsupportedMode(*backend, *mode); !why.empty()) {
      throw UsageError("--backend " + why);
    }
    const std::size_t count = parseGoalCount(opt->goals, "--goals");
    const auto selection = goalsets::parseSelection(opt->select);
    if (!selection || *selection == goalsets::Selection::kAll) {
      throw UsageError("--select: '" + opt->select + "' is not one of closest, random");
    }
    const std::uint64_t seed = parseSeed(opt->seed, "--seed");
    double budget = std::numeric_limits<double>::infinity();
    if (opt->time != "inf") budget = parseSeconds(opt->time, "--time");

    const auto checker = parseChecker(opt->checker, "--checker");
    const tasks::TaskContext context = tasks::loadContext(task);
    collision::CollisionWorld world = tasks::collisionWorld(task, context, q);
    world.setChecker(checker);
    const auto& query = task.queries[q];
    if (const std::string why = collision::startProblem(world, query.start); !why.empty()) {
      invalidStart(opt->single, opt->query, why);
    }
    const goalsets::GoalSet goals =
        goalsets::select(tasks::goalSet(task, context, q), *selection, count, seed, query.start);
    optimisation::OptimiserOptions options = planners::taskOptions(context, query);
    options.backend = *backend;
    options.mode = *mode;
    options.max_seconds = budget;
    options.solver.use_constraints = opt->constraints;
    options.use_distance_field = !opt->exact;
    options.seed = seed;
    const auto result = optimisation::optimiseToGoalSet(world, query.start, goals, options);

    std::filesystem::create_directories(opt->out);
    const bool solved = result.status == optimisation::OptimisationResult::Status::kSolved;
    const trajectory::Waypoints w(result.path.begin(), result.path.end());
    writeRunPath(opt->out, solved ? &w : nullptr);
    nlohmann::json progress = nlohmann::json::array();
    for (const auto& [t, len] : result.progress) {
      if (std::isfinite(len)) progress.push_back({{"time", t}, {"cost", len}});
    }
    nlohmann::json summary = {
        {"status", solved ? "solved" : "no_path"},
        {"task", task.name},
        {"task_digest", tasks::taskDigest(task, context)},
        {"query", q},
        {"planner", planners::optimiserName(*mode, *backend)},
        {"goals", goals.size()},
        {"select", opt->select},
        {"seed", seed},
        {"path_length", solved ? nlohmann::json(result.length) : nullptr},
        {"cost", solved ? nlohmann::json(result.cost) : nullptr},
        {"planning_time", result.seconds},
        {"iterations", result.iterations},
        // No --time: all starts, no bound (null).
        {"budget",
         {{"seconds", std::isfinite(budget) ? nlohmann::json(budget) : nlohmann::json(nullptr)}}},
        {"starts", result.starts},
        {"converged_starts", result.converged_starts},
        {"feasible_starts", result.feasible_starts},
        {"via_starts", result.via_starts},
        {"stop_reason", result.stop_reason},
        {"progress", progress},
        {"goal", solved ? goalJson(result.goal) : nullptr}};
    if (solved && *mode == optimisation::GoalMode::kContinuous) {
      summary["nearest_goal"] = goalJson(result.nearest_goal);
      summary["nearest_goal_distance"] = result.nearest_goal_distance;
    }
    writeRunSummary(opt->out, summary);
    writeRunView(task, context, q, opt->out, opt->view, "multigoal optimise");
    out << (solved ? "solved" : "no feasible result") << ": " << result.backend << " " << opt->mode
        << ", " << goals.size() << " goals, " << result.feasible_starts << "/" << result.starts
        << " starts feasible, path length " << (solved ? jsonNumber(result.length) : "-")
        << " rad, " << std::setprecision(3) << result.seconds << " s; wrote " << opt->out << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
