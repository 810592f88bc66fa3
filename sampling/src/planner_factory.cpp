#include "multigoal/sampling/planner_factory.h"

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "multigoal/core/errors.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/restarting_rrt_connect.h"
#include "multigoal/sampling/rrt_connect_star.h"

namespace multigoal::sampling {
namespace og = ompl::geometric;

namespace {
constexpr double kDefaultRange = 0.5;

struct Entry {
  SamplingPlanner planner;
  ompl::base::PlannerPtr (*make)(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                 std::uint64_t max_iterations);
};

ompl::base::PlannerPtr rrtConnectStar(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                      std::uint64_t max_iterations, bool shortcut) {
  RRTConnectStar::Options options;
  options.shortcut = shortcut;
  options.seed = seed;
  options.max_iterations = max_iterations;
  return std::make_shared<RRTConnectStar>(si, options);
}

template <class Planner>
ompl::base::PlannerPtr omplPlanner(const ompl::base::SpaceInformationPtr& si, std::uint64_t,
                                   std::uint64_t) {
  return std::make_shared<Planner>(si);
}

// The one table: name, what it is, how it is made.
const std::vector<Entry>& table() {
  static const std::vector<Entry> entries = {
      {{"RRTConnect*+S", "the paper's RRTConnect* with integrated short-cutting"},
       [](const auto& si, auto seed, auto n) { return rrtConnectStar(si, seed, n, true); }},
      {{"RRTConnect*", "RRTConnect* without short-cutting"},
       [](const auto& si, auto seed, auto n) { return rrtConnectStar(si, seed, n, false); }},
      {{"RRTConnect+S", "OMPL's RRTConnect restarted, each path short-cut"},
       [](const auto& si, auto seed, auto) -> ompl::base::PlannerPtr {
         return std::make_shared<RestartingRRTConnect>(si, false, seed);
       }},
      {{"MRRTConnect+S", "RRTConnect+S, the best path kept across restarts"},
       [](const auto& si, auto seed, auto) -> ompl::base::PlannerPtr {
         return std::make_shared<RestartingRRTConnect>(si, true, seed);
       }},
      {{"RRTConnect", "OMPL's RRTConnect: the first path"}, &omplPlanner<og::RRTConnect>},
      {{"RRT*", "OMPL's RRT*"}, &omplPlanner<og::RRTstar>},
      {{"InformedRRT*", "OMPL's Informed RRT*"}, &omplPlanner<og::InformedRRTstar>},
      {{"BIT*", "OMPL's Batch Informed Trees"}, &omplPlanner<og::BITstar>},
      {{"ABIT*", "OMPL's Advanced BIT*"}, &omplPlanner<og::ABITstar>},
      {{"AIT*", "OMPL's Adaptively Informed Trees"}, &omplPlanner<og::AITstar>},
      {{"LBTRRT", "OMPL's Lower Bound Tree RRT"}, &omplPlanner<og::LBTRRT>},
  };
  return entries;
}

}  // namespace

const std::vector<SamplingPlanner>& samplingPlanners() {
  static const std::vector<SamplingPlanner> planners = [] {
    std::vector<SamplingPlanner> out;
    for (const Entry& e : table()) out.push_back(e.planner);
    return out;
  }();
  return planners;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const Entry& e : table()) names.emplace_back(e.planner.name);
  return names;
}

ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                   std::uint64_t max_iterations) {
  for (const Entry& e : table()) {
    if (name != e.planner.name) continue;
    ompl::base::PlannerPtr planner = e.make(si, seed, max_iterations);
    seedStateSamplers(si, seed);
    // One spelling everywhere (OMPL calls RRT* "RRTstar", BIT* "kBITstar"): logs, results and
    // solution paths carry the name the planner was asked for by.
    planner->setName(name);
    // The same extension range as RRTConnect*, where the planner has one.
    if (planner->params().hasParam("range")) {
      planner->params().setParam("range", std::to_string(kDefaultRange));
    }
    return planner;
  }
  throw InvalidArgument(unknownPlanner(name, plannerNames()));
}

std::string unknownPlanner(const std::string& name, const std::vector<std::string>& known) {
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  return "unknown planner '" + name + "' (known: " + list + ")";
}

}  // namespace multigoal::sampling
