#include "multigoal/comparison/sweep_view.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "format.h"
#include "multigoal/comparison/runs_file.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/trajectory/path_csv.h"
#include "multigoal/view/view_page.h"

namespace multigoal::comparison {
namespace fs = std::filesystem;

namespace {

// A run chosen for the page and why: the median or the shortest of its group's solved runs.
struct Chosen {
  Row row;
  std::string role;  // "median" or "shortest"; "" for a group of one solved run
  std::size_t solved = 0, runs = 0;
};

std::string label(const Chosen& c) {
  return c.row.key.planner + ", N = " + c.row.key.goals.toString() +
         (c.role.empty() ? "" : ", " + c.role);
}

view::ViewPath viewPath(const Chosen& c, const std::string& dir) {
  view::ViewPath p;
  p.label = label(c);
  p.source = runPathFile(dir, c.row.key);
  p.waypoints = trajectory::readPathCsv(p.source, kinematics::kNumJoints);
  const Row& r = c.row;
  p.figures.emplace_back("planner", r.key.planner);
  p.figures.emplace_back("goals given",
                         r.key.goals.toString() + " (" + goalsets::toString(r.key.select) + ")");
  p.figures.emplace_back("budget", formatNumber(r.checkpoint) +
                                       (r.budget == BudgetUnit::kSeconds ? " s" : " iterations"));
  p.figures.emplace_back("seed", std::to_string(r.key.seed));
  p.figures.emplace_back(
      "run", (c.role.empty() ? std::string("the solved run")
                             : c.role + " of " + std::to_string(c.solved) + " solved") +
                 " (" + std::to_string(c.runs) + " run" + (c.runs == 1 ? "" : "s") + ")");
  p.figures.emplace_back("planning time", formatFixed(r.elapsed, 3) + " s");
  return p;
}

// The task of the runs: `given`, or the one task they hold, by its name.
tasks::Task runsTask(const std::vector<Row>& rows, const tasks::Task* given,
                     const std::string& runs_path) {
  if (given != nullptr) return *given;
  std::set<std::string> names;
  for (const Row& r : rows) names.insert(r.key.task);
  if (names.size() > 1) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InvalidArgument(runs_path + " holds the runs of several tasks (" + list +
                          "): give the task to draw");
  }
  const std::string& name = *names.begin();
  // A name, not a file: text from a runs file is never a path to load.
  if (name.find('.') != std::string::npos) {
    throw InvalidArgument(runs_path + ": task '" + name +
                          "' is not a task name (a file's?): give the task");
  }
  tasks::Task task;
  try {
    task = tasks::task(name);
  } catch (const DataError&) {
    throw InvalidArgument(runs_path + ": task '" + name +
                          "' is not a built-in task (a file's?): give the task");
  }
  if (task.name != name) {
    throw InvalidArgument(runs_path + ": task '" + name + "' loads as a task named '" + task.name +
                          "': give the task");
  }
  return task;
}

}  // namespace

std::string writeSweepView(const std::string& dir, const tasks::Task* given,
                           std::optional<std::size_t> query, std::vector<std::string>& warnings) {
  const fs::path root(dir);
  const std::string runs_path = (root / "runs.csv").string();
  const std::vector<Row> all_rows = readRows(runs_path);
  if (all_rows.empty()) throw DataError(runs_path + ": no runs yet");
  const tasks::Task task = runsTask(all_rows, given, runs_path);
  std::vector<Row> rows;
  for (const Row& r : all_rows) {
    if (r.key.task == task.name) rows.push_back(r);
  }
  if (rows.empty()) throw InvalidArgument(runs_path + ": no run of task " + task.name);
  std::size_t first = rows.front().key.query;
  for (const Row& r : rows) first = std::min(first, r.key.query);
  const std::size_t q = query.value_or(first);
  if (q >= task.queries.size()) {
    throw InvalidArgument("query " + std::to_string(q) + ": task " + task.name + " has " +
                          std::to_string(task.queries.size()) + " queries");
  }
  double last = 0.0;
  bool closest = false, any = false;
  for (const Row& r : rows) {
    last = std::max(last, r.checkpoint);
    if (r.key.query != q) continue;
    any = true;
    closest = closest || r.key.select == goalsets::Selection::kClosest;
  }
  if (!any) throw InvalidArgument("query " + std::to_string(q) + ": no run of it in " + runs_path);
  const auto select = closest ? goalsets::Selection::kClosest : goalsets::Selection::kRandom;

  // The runs of that query and selection at the last checkpoint, by planner (in the file's
  // order) and N.
  std::vector<std::string> planners;
  std::map<std::pair<std::string, GoalCount>, std::vector<Row>> groups;
  std::set<GoalCount> counts;
  for (const Row& r : rows) {
    if (r.key.query != q || r.key.select != select || r.checkpoint != last) continue;
    if (std::find(planners.begin(), planners.end(), r.key.planner) == planners.end()) {
      planners.push_back(r.key.planner);
    }
    counts.insert(r.key.goals);
    groups[{r.key.planner, r.key.goals}].push_back(r);
  }
  std::vector<GoalCount> ends;
  if (!counts.empty()) ends = {*counts.rbegin()};
  if (counts.size() > 1) ends.push_back(*counts.begin());

  // Medians of the largest N, of the smallest, then the shortest runs, in planner order.
  std::vector<Chosen> medians, shortest;
  for (const GoalCount n : ends) {
    for (const auto& planner : planners) {
      const auto it = groups.find({planner, n});
      if (it == groups.end()) continue;
      std::vector<Row> solved;
      for (const Row& r : it->second) {
        if (r.solved) solved.push_back(r);
      }
      if (solved.empty()) {
        warnings.push_back(planner + ", N = " + n.toString() + ": no solved run of query " +
                           std::to_string(q) + " to draw");
        continue;
      }
      std::sort(solved.begin(), solved.end(), [](const Row& a, const Row& b) {
        return std::tie(a.path_length, a.key.seed) < std::tie(b.path_length, b.key.seed);
      });
      const std::size_t runs = it->second.size();
      const std::size_t mid = (solved.size() - 1) / 2;
      medians.push_back({solved[mid], solved.size() > 1 ? "median" : "", solved.size(), runs});
      if (solved.front().path_length < solved[mid].path_length) {
        shortest.push_back({solved.front(), "shortest", solved.size(), runs});
      }
    }
  }
  std::vector<Chosen> chosen = medians;
  chosen.insert(chosen.end(), shortest.begin(), shortest.end());

  // Each path read and checked on its own: one that cannot be drawn costs only itself.
  const tasks::TaskContext context = tasks::loadContext(task);
  std::vector<view::ViewPath> paths;
  std::vector<std::string> left_out;
  for (const Chosen& c : chosen) {
    const std::string file = runPathFile(dir, c.row.key);
    std::error_code ignored;
    if (!fs::exists(file, ignored)) {
      warnings.push_back(label(c) + ": no path file " + file +
                         " (a run from before sweeps kept their paths?)");
      continue;
    }
    if (paths.size() == view::kMaxPaths) {
      left_out.push_back(label(c));
      continue;
    }
    try {
      view::ViewPath p = viewPath(c, dir);
      view::checkViewPath(context.model, p);
      paths.push_back(std::move(p));
    } catch (const std::exception& e) {  // a file or a path that cannot be drawn or timed
      warnings.push_back(label(c) + ": not drawn: " + e.what());
    }
  }
  if (!left_out.empty()) {
    std::string line = std::to_string(left_out.size()) + " path" +
                       (left_out.size() == 1 ? "" : "s") + " left out (a page holds at most " +
                       std::to_string(view::kMaxPaths) + "):";
    for (std::size_t i = 0; i < left_out.size(); ++i) line += (i ? "; " : " ") + left_out[i];
    warnings.push_back(line);
  }
  if (paths.empty()) {
    warnings.push_back("view.html not written: no path of query " + std::to_string(q) +
                       " to draw in " + dir);
    return "";
  }
  const std::string page = (root / "view.html").string();
  try {
    view::writeViewPage(page, view::viewData(task, context, q, paths, {}, &warnings));
  } catch (const DataError& e) {  // no viewer script, a page that cannot be written
    warnings.push_back(std::string("view.html not written: ") + e.what());
    return "";
  }
  return page;
}

bool removeSweepView(const std::string& dir) {
  const fs::path page = fs::path(dir) / "view.html";
  std::error_code ignored;
  return fs::is_regular_file(fs::symlink_status(page, ignored)) && fs::remove(page, ignored);
}

}  // namespace multigoal::comparison
