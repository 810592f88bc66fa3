// Speed of the time-optimal parameterisation. Run: build/benchmarks/bench_trajectory
#include <benchmark/benchmark.h>

#include "multigoal/core/random.h"
#include "multigoal/trajectory/time_optimal.h"

namespace {
using namespace multigoal::trajectory;

// A random-walk path: each waypoint moves every joint by up to +-0.5 rad, like a planner's
// short-cut path through clutter.
Waypoints randomPath(int waypoints, std::uint64_t seed) {
  multigoal::Random rng(seed);
  Waypoints w;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < waypoints; ++i) {
    for (int j = 0; j < 6; ++j) q[j] += rng.uniform(-0.5, 0.5);
    w.push_back(q);
  }
  return w;
}

const Eigen::VectorXd kVelocity = Eigen::VectorXd::Constant(6, M_PI);  // UR5: 180 deg/s
const Eigen::VectorXd kAcceleration = Eigen::VectorXd::Constant(6, 1.4);

void BM_TimeOptimal(benchmark::State& state) {
  const Waypoints w = randomPath(static_cast<int>(state.range(0)), 7);
  for (auto _ : state) {
    TimeOptimalTrajectory traj(w, kVelocity, kAcceleration);
    benchmark::DoNotOptimize(traj.duration());
  }
  state.SetLabel(
      "path " + std::to_string(pathLength(w)).substr(0, 5) + " rad, " +
      std::to_string(TimeOptimalTrajectory(w, kVelocity, kAcceleration).duration()).substr(0, 5) +
      " s");
}
BENCHMARK(BM_TimeOptimal)->Arg(2)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_StopAtWaypoints(benchmark::State& state) {
  const Waypoints w = randomPath(static_cast<int>(state.range(0)), 7);
  for (auto _ : state)
    benchmark::DoNotOptimize(stopAtWaypointsDuration(w, kVelocity, kAcceleration));
}
BENCHMARK(BM_StopAtWaypoints)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
