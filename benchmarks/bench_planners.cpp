// Speed and quality of every planner of the factory on both tasks, with the same goal sets
// (the 32 goal configurations closest to each start) and seeds. One anytime run per planner
// and query; the best path length is read off at 0.5, 1, 2 and 5 s.
//
//   build/benchmarks/bench_planners [--queries N] [--time S] [--planners A,B,...] [--out FILE]
//                                   [--checker spheres|fcl]
//   build/benchmarks/bench_planners --summarise FILE...     (tables from one or more runs)
//
// Each run appends a CSV row: task,query,planner,solved,first_solution_s,len_0.5,len_1,len_2,
// len_5 (empty where no path yet),iterations_per_s.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/tasks/task.h"

namespace {
using namespace multigoal;

const double kCheckpoints[] = {0.5, 1.0, 2.0, 5.0};

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

int summarise(const std::vector<std::string>& files) {
  // (task, planner) -> rows
  std::map<std::pair<std::string, std::string>, std::vector<std::vector<std::string>>> rows;
  std::vector<std::string> order;
  for (const auto& f : files) {
    std::ifstream in(f);
    for (std::string line; std::getline(in, line);) {
      const auto c = split(line, ',');
      if (c.size() != 10 || c[0] == "task") continue;
      if (std::find(order.begin(), order.end(), c[2]) == order.end()) order.push_back(c[2]);
      rows[{c[0], c[2]}].push_back(c);
    }
  }
  for (const char* task : {"cubicle", "vine"}) {
    std::printf("\n%s (32 closest goals)\n", task);
    std::printf(
        "| planner | solved | median first solution (s) | median length at 0.5 s | 1 s | 2 s | 5 s "
        "| iterations/s |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const auto& planner : order) {
      const auto it = rows.find({task, planner});
      if (it == rows.end()) continue;
      const auto& r = it->second;
      int solved = 0;
      std::vector<double> first;
      for (const auto& c : r) {
        if (c[3] == "1") {
          ++solved;
          first.push_back(std::stod(c[4]));
        }
      }
      std::printf("| %s | %d/%zu | %.3f |", planner.c_str(), solved, r.size(), median(first));
      for (std::size_t k = 0; k < 4; ++k) {
        // Median over all queries, an unsolved one counting as infinitely long; "-" when more
        // than half are unsolved at that time.
        std::vector<double> len;
        for (const auto& c : r) len.push_back(c[5 + k].empty() ? 1e300 : std::stod(c[5 + k]));
        const double m = median(len);
        if (m > 1e299) {
          std::printf(" - |");
        } else {
          std::printf(" %.2f |", m);
        }
      }
      std::vector<double> rate;
      for (const auto& c : r) rate.push_back(std::stod(c[9]));
      std::printf(" %.0f |\n", median(rate));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "--summarise") {
    return summarise(std::vector<std::string>(args.begin() + 1, args.end()));
  }
  int queries = 8;
  double seconds = 5.0;
  std::vector<std::string> names =
      multigoal::planners::plannerNames(multigoal::planners::Family::kSampling);
  std::string out = "bench_planners.csv";
  bool fcl = false;  // --checker fcl: FCL for every check instead of the sphere checker
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--queries") queries = std::stoi(args[i + 1]);
    if (args[i] == "--time") seconds = std::stod(args[i + 1]);
    if (args[i] == "--planners") names = split(args[i + 1], ',');
    if (args[i] == "--out") out = args[i + 1];
    if (args[i] == "--checker") fcl = args[i + 1] == "fcl";
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  std::ofstream csv(out, std::ios::app);
  for (const char* name : {"cubicle", "vine"}) {
    const tasks::Task task = tasks::task(name);
    const tasks::TaskContext context = tasks::loadContext(task);
    // Evenly spread queries of the task.
    for (int i = 0; i < queries; ++i) {
      const std::size_t k =
          static_cast<std::size_t>(i) * task.queries.size() / static_cast<std::size_t>(queries);
      // The query as `multigoal plan --query K --goals 32 --seed 1` prepares it.
      planners::GoalChoice choice;
      choice.count = goalsets::GoalCount(32);
      const auto query = planners::prepareQuery(task, context, k, choice,
                                                fcl ? collision::CollisionWorld::Checker::kFcl
                                                    : collision::CollisionWorld::Checker::kSpheres);
      for (const auto& planner : names) {
        const auto r =
            planners::plan(query, planners::plannerId(planner, planners::Family::kSampling),
                           planners::Budget::ofSeconds(seconds));
        const bool solved = r.solved();
        csv << name << ',' << k << ',' << planner << ',' << (solved ? 1 : 0) << ','
            << (solved ? r.time_to_first_solution : -1.0);
        for (double t : kCheckpoints) {
          double best = -1.0;
          for (const auto& p : r.progress) {
            if (p.time <= t) best = p.cost;
          }
          // Planners that stop at their first solution keep it.
          if (solved && best < 0.0 && r.planning_time <= t) best = r.length;
          csv << ',';
          if (best >= 0.0) csv << best;
        }
        csv << ',' << static_cast<double>(r.iterations) / r.planning_time << '\n' << std::flush;
        std::fprintf(stderr, "%s %zu %s: %s %.3f\n", name, k, planner.c_str(),
                     solved ? "solved" : "no path", solved ? r.length : 0.0);
      }
    }
  }
  return 0;
}
