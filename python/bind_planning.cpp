#include "bindings.h"

#include <cstdint>
#include <limits>
#include <mutex>
#include <string>

#include "arguments.h"
#include "loaded_task.h"
#include "multigoal/core/errors.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"

namespace multigoal::python {
namespace {

// A run's budget from time= and iterations=: one of them, by the Budget's one rule.
planners::Budget budgetOf(const py::handle& time, const py::handle& iterations) {
  if (!time.is_none() && !iterations.is_none()) {
    throw InvalidArgument("time and iterations: give one budget, not both");
  }
  if (!iterations.is_none()) {
    return planners::Budget::ofIterations(static_cast<std::uint64_t>(
        integerArg(iterations, "iterations", 1, std::numeric_limits<long long>::max())));
  }
  if (time.is_none()) throw InvalidArgument("give a budget: time=SECONDS or iterations=N");
  const double seconds = numberArg(time, "time");
  if (const std::string why = planners::Budget::secondsProblem(seconds); !why.empty()) {
    throw InvalidArgument("time: " + shown(time) + " " + why);
  }
  return planners::Budget::ofSeconds(seconds);
}

py::dict plan(const LoadedTask& t, const py::handle& query, const py::handle& planner_arg,
              const py::handle& goals_arg, const py::handle& select_arg, const py::handle& time,
              const py::handle& iterations, const py::handle& seed_arg,
              const py::handle& collision_free, const py::handle& checker) {
  const std::string planner = textArg(planner_arg, "planner");
  const auto id = planners::plannerId(planner);
  const planners::Budget budget = budgetOf(time, iterations);
  const planners::PreparedQuery q =
      prepared(t, query, goals_arg, select_arg, seed_arg, collision_free, checker);
  if (!q.start_problem.empty()) {
    throw InvalidArgument("query " + std::to_string(q.index) + ": " + q.start_problem);
  }
  if (q.goals.empty()) {
    throw InvalidArgument("query " + std::to_string(q.index) + ": " +
                          (q.no_goals.empty() ? std::string("no goal configuration") : q.no_goals));
  }
  planners::PlanResult r;
  {
    // Planning holds no Python object, so other Python threads run meanwhile; but Debian's
    // sequential MUMPS (Ipopt's) keeps global state, so the optimiser and the hybrid, which may
    // run Ipopt, run one at a time in the process.
    py::gil_scoped_release release;
    static std::mutex solver;
    std::unique_lock<std::mutex> one_at_a_time(solver, std::defer_lock);
    if (id.family != planners::Family::kSampling) one_at_a_time.lock();
    r = planners::plan(q, id, budget);
  }
  const bool solved = r.solved();
  py::dict d;
  d["solved"] = solved;
  d["reason"] = r.reason;
  d["planner"] = r.planner;
  d["path"] = solved ? py::object(pathArray(r.path)) : py::object(py::none());
  d["path_length"] = solved ? py::object(py::float_(r.length)) : py::object(py::none());
  d["length"] = d["path_length"];  // the name before 2026-12-24; kept for one release
  d["goal"] = solved ? py::object(goalDict(r.goal, r.goal_index)) : py::object(py::none());
  d["goals"] = q.goals.size();
  d["seed"] = q.seed;
  d["planning_time"] = r.planning_time;
  d["time_to_first_solution"] = r.time_to_first_solution >= 0
                                    ? py::object(py::float_(r.time_to_first_solution))
                                    : py::object(py::none());
  d["iterations"] = r.iterations;
  py::list progress;
  for (const auto& p : r.progress) progress.append(py::make_tuple(p.time, p.cost, p.rank));
  d["progress"] = progress;
  return d;
}

}  // namespace

void bindPlanning(py::module_& m) {
  m.def("plan", &plan, py::arg("task"), py::arg("query"),
        py::arg("planner") = planners::kDefaultPlanner, py::arg("goals") = "32",
        py::arg("select") = "closest", py::arg("time") = py::none(),
        py::arg("iterations") = py::none(), py::arg("seed") = 1, py::arg("collision_free") = true,
        py::arg("checker") = "spheres",
        "Plans a query of the task to its goal set with any planner of the registry "
        "(multigoal.planners()), within time=SECONDS (at most 1e6) or iterations=N (runs that "
        "repeat bit for bit for a seed with RRTConnect*+S, the optimiser and the hybrid; OMPL's "
        "BIT* family seeds itself from the clock). "
        "The query is prepared as `multigoal plan` prepares it (goals chosen from the "
        "collision-free ones by the checker, the run's seed mixed from seed and query), so the "
        "same arguments give the CLI's path. Returns a dict: solved, reason, planner, path "
        "(N x 6 array), path_length (rad; alias length), goal (index, q, pose, ik_index, "
        "equivalent_index, rank), goals, seed (the run's), planning_time, "
        "time_to_first_solution, iterations, progress [(time, length, rank)].");

  m.def(
      "optimise",
      [](const LoadedTask& t, const py::handle& query, const py::handle& mode_arg,
         const py::handle& backend_arg, const py::handle& goals, const py::handle& select,
         const py::handle& time, const py::handle& iterations, const py::handle& seed,
         const py::handle& collision_free, const py::handle& checker) {
        // The optimiser's registry name, as the registry spells it.
        const std::string mode_text = textArg(mode_arg, "mode");
        const std::string b = textArg(backend_arg, "backend");
        const auto mode = optimisation::parseGoalMode(mode_text);
        if (!mode) {
          throw InvalidArgument("mode: '" + mode_text + "' is not one of discrete, continuous");
        }
        const auto backend = optimisation::parseBackend(b);
        if (!backend) {
          throw InvalidArgument("backend: '" + b +
                                "' is not one of ipopt, nlopt, nlopt-auglag, ceres");
        }
        return plan(t, query, py::str(planners::optimiserName(*mode, *backend)), goals, select,
                    time, iterations, seed, collision_free, checker);
      },
      py::arg("task"), py::arg("query"), py::arg("mode") = "discrete", py::arg("backend") = "ipopt",
      py::arg("goals") = "32", py::arg("select") = "closest", py::arg("time") = py::none(),
      py::arg("iterations") = py::none(), py::arg("seed") = 1, py::arg("collision_free") = true,
      py::arg("checker") = "spheres",
      "The goal-set optimiser (mode discrete or continuous; backend ipopt, nlopt, nlopt-auglag "
      "or ceres) through plan(): the same result dict.");

  m.def(
      "planners", [] { return planners::plannerNames(); },
      "Every planner name, of the three families.");
  m.def(
      "planner_table", [] { return planners::plannerTable(); },
      "Every planner as (name, what it is), the registry's order.");
}

}  // namespace multigoal::python
