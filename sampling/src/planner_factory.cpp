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
}  // namespace

std::vector<std::string> plannerNames() {
  return {"RRTConnect*+S", "RRTConnect*", "RRTConnect+S", "MRRTConnect+S", "RRTConnect", "RRT*",
          "InformedRRT*",  "BIT*",        "ABIT*",        "AIT*",          "LBTRRT"};
}

ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                   std::uint64_t max_iterations) {
  ompl::base::PlannerPtr planner;
  if (name == "RRTConnect*+S" || name == "RRTConnect*") {
    RRTConnectStar::Options options;
    options.shortcut = name == "RRTConnect*+S";
    options.seed = seed;
    options.max_iterations = max_iterations;
    planner = std::make_shared<RRTConnectStar>(si, options);
  }
  if (name == "RRTConnect+S") planner = std::make_shared<RestartingRRTConnect>(si, false, seed);
  if (name == "MRRTConnect+S") planner = std::make_shared<RestartingRRTConnect>(si, true, seed);
  if (name == "RRTConnect") planner = std::make_shared<og::RRTConnect>(si);
  if (name == "RRT*") planner = std::make_shared<og::RRTstar>(si);
  if (name == "InformedRRT*") planner = std::make_shared<og::InformedRRTstar>(si);
  if (name == "BIT*") planner = std::make_shared<og::BITstar>(si);
  if (name == "ABIT*") planner = std::make_shared<og::ABITstar>(si);
  if (name == "AIT*") planner = std::make_shared<og::AITstar>(si);
  if (name == "LBTRRT") planner = std::make_shared<og::LBTRRT>(si);
  if (planner) {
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
