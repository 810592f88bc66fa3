#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/goalsets/goal_set.h"

namespace multigoal::cli {

Command addGoalsCommand(CLI::App& app) {
  struct Options {
    std::string robot = "ur5";
    std::string limits = "full";
    std::vector<std::string> pose;
    std::vector<std::string> start;
    std::string select = "all";
    std::string count;
    std::string seed = "1";
    double q6_hint = 0.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "goals", "The goal set of a flange pose: IK solutions x equivalent configurations, as CSV");
  cmd->add_option("--robot", opt->robot, "Robot name (ur3, ur5, ...) or robot file")
      ->capture_default_str();
  // --profile as plan and import spell it; --limits, its name before 2026-12-24, for one release.
  cmd->add_option("--profile,--limits", opt->limits,
                  "Joint-limit profile (full, cubicle, vine) or file")
      ->capture_default_str();
  cmd->add_option("--pose", opt->pose, "Flange pose in the base frame: X Y Z QW QX QY QZ")
      ->required()
      ->expected(0, 32);
  cmd->add_option("--start", opt->start, "Start configuration Q1..Q6 (rad): adds distance, rank")
      ->expected(0, 32);
  cmd->add_option("--select", opt->select, "closest | random | all")->capture_default_str();
  // --goals N|all as plan and compare spell it; --count, its name before 2026-12-24.
  cmd->add_option("--goals,--count", opt->count,
                  "How many goals to select, N or all (default: all)");
  cmd->add_option("--seed", opt->seed, "Seed of the random selection")->capture_default_str();
  cmd->add_option("--q6", opt->q6_hint, "q6 to use at a wrist singularity (rad)")
      ->capture_default_str();

  return [opt](std::ostream& out) {
    checkAngle(opt->q6_hint, "--q6");
    const kinematics::Pose pose = parsePose(opt->pose, "--pose");
    std::optional<kinematics::Configuration> start;
    if (!opt->start.empty()) start = parseConfiguration(opt->start, "--start");
    const auto selection = goalsets::parseSelection(opt->select);
    if (!selection) {
      throw UsageError("--select: '" + opt->select + "' is not one of closest, random, all");
    }
    if (*selection == goalsets::Selection::kClosest && !start) {
      throw UsageError("--select closest needs --start");
    }
    const goalsets::GoalCount count =
        opt->count.empty() ? goalsets::GoalCount::all() : parseGoalCount(opt->count, "--goals");
    const std::uint64_t seed = parseSeed(opt->seed, "--seed");

    const kinematics::UrModel model = kinematics::urModel(opt->robot);
    const goalsets::JointLimits limits =
        goalsets::intersect(goalsets::jointLimitProfile(opt->limits), model);
    const goalsets::GoalSet all = goalsets::computeGoalConfigurations(
        model, limits, {pose}, kinematics::Pose::Identity(), opt->q6_hint);
    if (all.empty()) {
      throw std::domain_error("pose unreachable within profile '" + limits.name + "'");
    }
    const goalsets::GoalSet chosen =
        goalsets::select(all, *selection, count.of(all.size()), seed, start);

    out << "ik_index,equivalent_index,q1,q2,q3,q4,q5,q6";
    if (start) out << ",distance,rank";
    out << '\n' << std::setprecision(12);
    for (const auto& g : chosen) {
      out << g.ik_index << ',' << g.equivalent_index;
      for (int j = 0; j < kinematics::kNumJoints; ++j) out << ',' << g.q[j] + 0.0;  // no "-0"
      if (start) out << ',' << g.distance << ',' << g.rank;
      out << '\n';
    }
    return static_cast<int>(kExitOk);
  };
}

}  // namespace multigoal::cli
