// `multigoal view`: the 3D page of a query and its paths (multigoal::view does the work).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/trajectory/path_csv.h"
#include "multigoal/view/view_page.h"

namespace multigoal::cli {
namespace {

std::string text(const nlohmann::json& summary, const char* key) {
  const auto it = summary.find(key);
  if (it == summary.end() || it->is_null()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

// A path.csv, or a plan/optimise output directory: its path.csv, and its summary.json's figures.
view::ViewPath readRun(const std::string& given, const std::string& task_name, std::size_t query,
                       const std::string& query_id, std::vector<std::string>& warnings) {
  namespace fs = std::filesystem;
  view::ViewPath path;
  std::error_code ignored;
  if (!fs::is_directory(given, ignored)) {
    path.label = fs::path(given).filename().string();
    path.source = given;
    path.waypoints = trajectory::readPathCsv(given, kinematics::kNumJoints);
    return path;
  }
  const std::string csv = (fs::path(given) / "path.csv").string();
  const std::string json_file = (fs::path(given) / "summary.json").string();
  nlohmann::json summary = nlohmann::json::object();
  if (fs::exists(json_file, ignored)) {
    requireRegularFile(json_file);
    std::ifstream in(json_file, std::ios::binary);
    summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_discarded() || !summary.is_object()) {
      throw DataError(json_file + ": not a run's summary (a JSON object)");
    }
  }
  if (!fs::exists(csv, ignored)) {
    const std::string status = text(summary, "status");
    throw DataError(given + ": no path.csv" +
                    (status.empty() ? "" : " (the run's status is " + messageText(status) + ")"));
  }
  path.source = csv;
  path.waypoints = trajectory::readPathCsv(csv, kinematics::kNumJoints);
  const std::string planner = text(summary, "planner");
  const std::string goals = text(summary, "goals");
  path.label = planner.empty() ? fs::path(given).filename().string() : planner;
  if (!goals.empty()) path.label += ", N = " + goals;
  if (!planner.empty()) path.figures.emplace_back("planner", planner);
  if (!goals.empty())
    path.figures.emplace_back("goals given", goals + " (" + text(summary, "select") + ")");
  if (const auto t = summary.find("planning_time"); t != summary.end() && t->is_number()) {
    path.figures.emplace_back("planning time", formatFixed(t->get<double>(), 3) + " s");
  }
  if (const std::string i = text(summary, "iterations"); !i.empty()) {
    path.figures.emplace_back("iterations", i);
  }
  // The budget the run was given: {"iterations": N} or {"seconds": T} (null: none).
  if (const auto b = summary.find("budget"); b != summary.end() && b->is_object()) {
    if (const auto n = b->find("iterations"); n != b->end() && n->is_number_unsigned()) {
      path.figures.emplace_back("budget", n->dump() + " iterations");
    } else if (const auto t = b->find("seconds"); t != b->end() && t->is_number()) {
      path.figures.emplace_back("budget", t->dump() + " s");
    } else if (t != b->end() && t->is_null()) {
      path.figures.emplace_back("budget", "none (every start)");
    }
  }
  const std::string ran_task = text(summary, "task");
  const std::string ran_query = text(summary, "query_id");
  if ((!ran_task.empty() && ran_task != task_name) ||
      (!ran_query.empty() && ran_query != query_id)) {
    warnings.push_back(messageText(given) + ": planned for " + messageText(ran_task) + " query " +
                       messageText(ran_query) + ", drawn with " + messageText(task_name) +
                       " query " + messageText(query_id) + " (index " + std::to_string(query) +
                       ")");
  }
  return path;
}

}  // namespace

void writeRunView(const tasks::Task& task, const tasks::TaskContext& context, std::size_t query,
                  const std::string& dir, bool wanted, const std::string& command) {
  namespace fs = std::filesystem;
  const fs::path page = fs::path(dir) / "view.html";
  std::error_code ignored;
  if (!wanted || !fs::exists(fs::path(dir) / "path.csv", ignored)) {
    if (fs::is_regular_file(fs::symlink_status(page, ignored))) fs::remove(page, ignored);
    return;
  }
  std::vector<std::string> warnings;
  try {
    const std::vector<view::ViewPath> paths = {
        readRun(dir, task.name, query, task.queries[query].id, warnings)};
    view::writeViewPage(page.string(), view::viewData(task, context, query, paths, {}, &warnings));
  } catch (const std::exception& e) {
    // The run's own outputs are written and stand; the page is an extra, and an earlier run's
    // page does not stay beside them.
    if (fs::is_regular_file(fs::symlink_status(page, ignored))) fs::remove(page, ignored);
    std::cerr << command << ": warning: view.html not written: " << messageText(e.what(), 400)
              << '\n';
    return;
  }
  for (const auto& w : warnings) std::cerr << command << ": warning: " << messageText(w) << '\n';
}

Command addViewCommand(CLI::App& app) {
  struct Options {
    std::string task;
    std::string query = "0";
    std::vector<std::string> paths;
    std::vector<std::string> labels;
    std::string out;
    SingleQuery single;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write a self-contained 3D page (HTML) of a query: its scene, the arm, its goal set and "
      "paths, animated");
  cmd->add_option("--task", opt->task,
                  "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                  "--start and --goal-pose");
  addSingleQueryOptions(*cmd, opt->single);
  cmd->add_option("--query", opt->query, "Query index")->capture_default_str();
  cmd->add_option("--path", opt->paths,
                  "A path CSV, or a plan/optimise output directory (its path.csv and "
                  "summary.json); repeat to compare paths")
      ->required();
  cmd->add_option("--label", opt->labels, "A label for each --path, in order");
  cmd->add_option("--out", opt->out, "The page to write (HTML)")->required();

  return [opt](std::ostream& out) {
    if (!opt->labels.empty() && opt->labels.size() != opt->paths.size()) {
      throw UsageError("--label: " + std::to_string(opt->labels.size()) + " labels for " +
                       std::to_string(opt->paths.size()) + " paths");
    }
    const tasks::Task task = taskOrQuery(opt->task, opt->single);
    const std::size_t q = parseQueryIndex(opt->query, task.queries.size(), "--query");
    const tasks::TaskContext context = tasks::loadContext(task);
    std::vector<std::string> warnings;
    std::vector<view::ViewPath> paths;
    for (std::size_t i = 0; i < opt->paths.size(); ++i) {
      paths.push_back(readRun(opt->paths[i], task.name, q, task.queries[q].id, warnings));
      if (!opt->labels.empty()) paths.back().label = opt->labels[i];
    }
    const std::string data = view::viewData(task, context, q, paths, {}, &warnings);
    view::writeViewPage(opt->out, data);
    for (const auto& w : warnings) std::cerr << "multigoal view: warning: " << w << '\n';
    std::error_code ignored;
    out << "wrote " << opt->out << " (" << paths.size() << " path" << (paths.size() == 1 ? "" : "s")
        << ", " << std::filesystem::file_size(opt->out, ignored) / 1024 << " KB)\n";
    return static_cast<int>(kExitOk);
  };
}

}  // namespace multigoal::cli
