#include "multigoal/comparison/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "format.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal::comparison {

Interval meanInterval(const std::vector<double>& values) {
  Interval r;
  r.n = values.size();
  if (values.empty()) {
    r.mean = r.half_width = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n < 2) {
    r.half_width = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double squares = 0.0;
  for (double v : values) squares += (v - r.mean) * (v - r.mean);
  const double sd = std::sqrt(squares / static_cast<double>(r.n - 1));
  const boost::math::students_t t(static_cast<double>(r.n - 1));
  r.half_width = boost::math::quantile(t, 0.975) * sd / std::sqrt(static_cast<double>(r.n));
  return r;
}

namespace {

// Nearest-rank percentile of sorted values.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using GroupKey =
    std::tuple<std::string, std::string, goalsets::Selection, GoalCount, BudgetUnit, double>;

}  // namespace

std::vector<Summary> summarise(const std::vector<Row>& rows) {
  // Groups in first-seen order; within a task, planner and selection the N = 1 rows are the
  // baseline of the improvement, matched by (query, seed).
  std::vector<GroupKey> order;
  std::map<GroupKey, std::vector<const Row*>> groups;
  for (const Row& r : rows) {
    const GroupKey k{r.key.task, r.key.planner, r.key.select, r.key.goals, r.budget, r.checkpoint};
    auto& g = groups[k];
    if (g.empty()) order.push_back(k);
    g.push_back(&r);
  }
  std::vector<Summary> out;
  for (const GroupKey& k : order) {
    const auto& g = groups.at(k);
    Summary s;
    std::tie(s.task, s.planner, s.select, s.goals, s.budget, s.checkpoint) = k;
    s.runs = g.size();
    std::vector<double> lengths, times, ranks, firsts, gaps, gaps_all;
    double goal_sum = 0.0;
    for (const Row* r : g) {
      goal_sum += static_cast<double>(r->goal_count);
      if (!r->solved) continue;
      ++s.solved;
      lengths.push_back(r->path_length);
      times.push_back(r->execution_time);
      ranks.push_back(r->goal_rank);
      if (r->time_to_first >= 0.0) firsts.push_back(r->time_to_first);
      if (r->lower_bound > 0.0) gaps.push_back(r->path_length / r->lower_bound);
      if (r->lower_bound_all > 0.0) gaps_all.push_back(r->path_length / r->lower_bound_all);
    }
    s.gap = meanInterval(gaps);
    s.gap_all = meanInterval(gaps_all);
    s.goal_count = goal_sum / static_cast<double>(g.size());
    s.length = meanInterval(lengths);
    s.execution_time = meanInterval(times);
    s.time_to_first = meanInterval(firsts);
    s.median_rank = median(ranks);
    s.rank_90 = percentile(ranks, 0.9);
    const GroupKey base{s.task, s.planner, s.select, GoalCount(1), s.budget, s.checkpoint};
    std::vector<double> dl, dt;
    if (const auto it = groups.find(base); it != groups.end()) {
      std::map<std::pair<std::size_t, std::uint64_t>, const Row*> one;
      for (const Row* r : it->second) {
        if (r->solved) one[{r->key.query, r->key.seed}] = r;
      }
      for (const Row* r : g) {
        const auto b = one.find({r->key.query, r->key.seed});
        if (!r->solved || b == one.end()) continue;
        if (b->second->path_length > 0.0) {
          dl.push_back(100.0 * (1.0 - r->path_length / b->second->path_length));
        }
        if (b->second->execution_time > 0.0) {
          dt.push_back(100.0 * (1.0 - r->execution_time / b->second->execution_time));
        }
      }
    }
    s.length_improvement = meanInterval(dl);
    s.time_improvement = meanInterval(dt);
    out.push_back(s);
  }
  // A stable, readable order whatever order the runs finished in: task, planner, selection,
  // N (ascending, all last), checkpoint.
  std::stable_sort(out.begin(), out.end(), [&](const Summary& a, const Summary& b) {
    return std::make_tuple(a.task, a.planner, a.select, a.goals, a.checkpoint) <
           std::make_tuple(b.task, b.planner, b.select, b.goals, b.checkpoint);
  });
  return out;
}

namespace {

std::string field(double v) { return std::isfinite(v) ? formatNumber(v) : ""; }

std::string fixed(double v, int digits) { return std::isfinite(v) ? formatFixed(v, digits) : "-"; }

std::string withInterval(const Interval& i, int digits) {
  if (i.n == 0) return "-";
  return fixed(i.mean, digits) +
         (std::isfinite(i.half_width) ? " ± " + fixed(i.half_width, digits) : "");
}

}  // namespace

std::string formatSummaryCsv(const std::vector<Summary>& summaries) {
  std::ostringstream s;
  s << "task,planner,select,goals,goal_count,budget,checkpoint,runs,solved,length_mean,"
       "length_ci95,execution_time_mean,execution_time_ci95,length_improvement_pct,"
       "length_improvement_ci95,time_improvement_pct,time_improvement_ci95,improvement_pairs,"
       "median_rank,rank_p90,time_to_first_mean,time_to_first_ci95,gap_mean,gap_ci95,"
       "gap_all_mean,gap_all_ci95\n";
  for (const Summary& m : summaries) {
    s << m.task << ',' << m.planner << ',' << goalsets::toString(m.select) << ','
      << m.goals.toString() << ',' << field(m.goal_count) << ',' << toString(m.budget) << ','
      << field(m.checkpoint) << ',' << m.runs << ',' << m.solved << ',' << field(m.length.mean)
      << ',' << field(m.length.half_width) << ',' << field(m.execution_time.mean) << ','
      << field(m.execution_time.half_width) << ',' << field(m.length_improvement.mean) << ','
      << field(m.length_improvement.half_width) << ',' << field(m.time_improvement.mean) << ','
      << field(m.time_improvement.half_width) << ',' << m.length_improvement.n << ','
      << field(m.median_rank) << ',' << field(m.rank_90) << ',' << field(m.time_to_first.mean)
      << ',' << field(m.time_to_first.half_width) << ',' << field(m.gap.mean) << ','
      << field(m.gap.half_width) << ',' << field(m.gap_all.mean) << ','
      << field(m.gap_all.half_width) << '\n';
  }
  return s.str();
}

std::string formatSummaryTable(const std::vector<Summary>& summaries) {
  std::map<std::string, double> last;
  for (const Summary& m : summaries) last[m.task] = std::max(last[m.task], m.checkpoint);
  std::ostringstream s;
  s << "| task | planner | select | N | budget | solved | length (rad) | length / bound | "
       "shorter than N=1 (%) | execution time (s) | faster than N=1 (%) | median goal rank |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Summary& m : summaries) {
    if (m.checkpoint != last[m.task]) continue;
    const bool one = m.goals == GoalCount(1);
    s << "| " << m.task << " | " << m.planner << " | " << goalsets::toString(m.select) << " | "
      << m.goals.toString() << " | " << formatNumber(m.checkpoint)
      << (m.budget == BudgetUnit::kSeconds ? " s" : " it") << " | " << m.solved << "/" << m.runs
      << " | " << withInterval(m.length, 2) << " | " << withInterval(m.gap_all, 2) << " | "
      << (one ? "-" : withInterval(m.length_improvement, 1)) << " | "
      << withInterval(m.execution_time, 2) << " | "
      << (one ? "-" : withInterval(m.time_improvement, 1)) << " | " << fixed(m.median_rank, 0)
      << " |\n";
  }
  return s.str();
}

}  // namespace multigoal::comparison
