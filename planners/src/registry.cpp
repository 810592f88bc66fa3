#include "multigoal/planners/registry.h"

#include <algorithm>

#include "multigoal/core/errors.h"
#include "multigoal/planners/optimiser_planner.h"
#include "multigoal/sampling/planner_factory.h"

namespace multigoal::planners {
namespace {

constexpr optimisation::GoalMode kModes[] = {optimisation::GoalMode::kDiscrete,
                                             optimisation::GoalMode::kContinuous};
constexpr optimisation::Backend kBackends[] = {
    optimisation::Backend::kIpopt, optimisation::Backend::kNloptSlsqp,
    optimisation::Backend::kNloptAuglag, optimisation::Backend::kCeres};

// "PREFIX-MODE" or "PREFIX-MODE-BACKEND" (Ipopt is the default backend).
std::string modeBackendName(const std::string& prefix, optimisation::GoalMode mode,
                            optimisation::Backend backend) {
  if (const std::string why = optimisation::unsupportedMode(backend, mode); !why.empty()) {
    throw InvalidArgument(why);
  }
  std::string name = prefix + "-" + optimisation::toString(mode);
  if (backend != optimisation::Backend::kIpopt) name += std::string("-") + toString(backend);
  return name;
}

// Every planner of the optimiser and hybrid families the registry knows, in the order names
// are listed: the optimiser's, then the hybrid's.
std::vector<PlannerId> modeBackendPlanners() {
  std::vector<PlannerId> out;
  for (const Family family : {Family::kOptimiser, Family::kHybrid}) {
    for (const auto backend : kBackends) {
      for (const auto mode : kModes) {
        if (!optimisation::unsupportedMode(backend, mode).empty()) continue;
        out.push_back({family,
                       family == Family::kOptimiser ? optimiserName(mode, backend)
                                                    : hybridName(mode, backend),
                       mode, backend});
      }
    }
  }
  return out;
}

}  // namespace

std::string optimiserName(optimisation::GoalMode mode, optimisation::Backend backend) {
  return modeBackendName("optimiser", mode, backend);
}

std::string hybridName(optimisation::GoalMode mode, optimisation::Backend backend) {
  return modeBackendName("hybrid", mode, backend);
}

std::optional<PlannerId> parsePlanner(const std::string& name) {
  const auto sampling_names = sampling::plannerNames();
  if (std::find(sampling_names.begin(), sampling_names.end(), name) != sampling_names.end()) {
    return PlannerId{Family::kSampling, name, {}, {}};
  }
  for (const PlannerId& id : modeBackendPlanners()) {
    if (id.name == name) return id;
  }
  return std::nullopt;
}

PlannerId plannerId(const std::string& name, std::optional<Family> family) {
  const auto id = parsePlanner(name);
  if (!id || (family && id->family != *family)) throw InvalidArgument(unknownPlanner(name, family));
  return *id;
}

std::string unknownPlanner(const std::string& name, std::optional<Family> family) {
  return sampling::unknownPlanner(name, plannerNames(family));
}

std::string plannerHelp() {
  std::string sampling_names, others;
  for (const auto& s : sampling::plannerNames()) {
    sampling_names += (sampling_names.empty() ? "" : ", ") + s;
  }
  return "Planner of any family: " + sampling_names +
         "; optimiser-MODE[-BACKEND] and hybrid-MODE[-BACKEND] (MODE discrete | continuous, "
         "BACKEND nlopt | nlopt-auglag | ceres; Ipopt by default)";
}

std::vector<std::pair<std::string, std::string>> plannerTable() {
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& p : sampling::samplingPlanners()) rows.emplace_back(p.name, p.description);
  for (const PlannerId& id : modeBackendPlanners()) {
    const std::string solver =
        std::string(id.mode == optimisation::GoalMode::kDiscrete ? "to the goal configurations"
                                                                 : "to the goal poses") +
        ", solved by " + optimisation::toString(id.backend);
    rows.emplace_back(id.name, id.family == Family::kOptimiser
                                   ? "the goal-set optimiser " + solver
                                   : "RRTConnect*+S, then the goal-set optimiser " + solver);
  }
  return rows;
}

std::vector<std::string> plannerNames(std::optional<Family> family) {
  std::vector<std::string> names;
  if (!family || *family == Family::kSampling) names = sampling::plannerNames();
  for (const PlannerId& id : modeBackendPlanners()) {
    if (!family || *family == id.family) names.push_back(id.name);
  }
  return names;
}

ompl::base::PlannerPtr makePlanner(const PlannerId& id, const ompl::base::SpaceInformationPtr& si,
                                   const PlannerSettings& settings) {
  if (id.family == Family::kSampling) {
    return sampling::makePlanner(id.name, si, settings.seed, settings.budget.iterations());
  }
  if (!settings.world) {
    throw InvalidArgument("planner " + id.name + ": the optimiser needs the collision world");
  }
  optimisation::OptimiserOptions options = settings.optimiser;
  options.mode = id.mode;
  options.backend = id.backend;
  options.seed = settings.seed;
  if (id.family == Family::kHybrid) {
    return std::make_shared<HybridPlanner>(si, settings.world, options, settings.hybrid,
                                           settings.seed, settings.budget);
  }
  return std::make_shared<OptimiserPlanner>(si, settings.world, options, settings.budget);
}

}  // namespace multigoal::planners
