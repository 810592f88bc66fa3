// Speed of the kinematics and goal-set layers. Run: build/benchmarks/bench_kinematics
// Inputs are drawn before timing; each iteration cycles through 1024 precomputed inputs so
// the branch predictor does not learn a single pose.
#include <benchmark/benchmark.h>

#include <vector>

#include "multigoal/core/random.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"

namespace {
using namespace multigoal;
using kinematics::Configuration;

constexpr std::size_t kInputs = 1024;

std::vector<Configuration> randomConfigurations() {
  Random rng(1);
  std::vector<Configuration> qs(kInputs);
  for (auto& q : qs) {
    for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-M_PI, M_PI);
  }
  return qs;
}

const kinematics::UrModel& ur5() {
  static const kinematics::UrModel model = kinematics::urModel("ur5");
  return model;
}

void BM_Ur5ForwardKinematicsAllFrames(benchmark::State& state) {
  const auto qs = randomConfigurations();
  std::size_t i = 0;
  for (auto _ : state) {
    auto frames = kinematics::forwardKinematics(ur5(), qs[i++ % kInputs]);
    benchmark::DoNotOptimize(frames);
  }
}
BENCHMARK(BM_Ur5ForwardKinematicsAllFrames);

void BM_Ur5FlangePose(benchmark::State& state) {
  const auto qs = randomConfigurations();
  std::size_t i = 0;
  for (auto _ : state) {
    auto pose = kinematics::flangePose(ur5(), qs[i++ % kInputs]);
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_Ur5FlangePose);

void BM_Ur5InverseKinematics(benchmark::State& state) {
  std::vector<kinematics::Pose> poses;
  for (const auto& q : randomConfigurations()) poses.push_back(kinematics::flangePose(ur5(), q));
  std::size_t i = 0;
  long solutions = 0;
  for (auto _ : state) {
    auto ik = kinematics::inverseKinematics(ur5(), poses[i++ % kInputs]);
    solutions += ik.count;
    benchmark::DoNotOptimize(ik);
  }
  state.counters["solutions_per_call"] =
      benchmark::Counter(static_cast<double>(solutions) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_Ur5InverseKinematics);

// The figure: calls that return all 8 solutions.
void BM_Ur5InverseKinematicsEightSolutions(benchmark::State& state) {
  std::vector<kinematics::Pose> poses;
  for (const auto& q : randomConfigurations()) {
    const kinematics::Pose pose = kinematics::flangePose(ur5(), q);
    if (kinematics::inverseKinematics(ur5(), pose).count == 8) poses.push_back(pose);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto ik = kinematics::inverseKinematics(ur5(), poses[i++ % poses.size()]);
    benchmark::DoNotOptimize(ik);
  }
}
BENCHMARK(BM_Ur5InverseKinematicsEightSolutions);

void BM_Ur5Jacobian(benchmark::State& state) {
  const auto qs = randomConfigurations();
  std::size_t i = 0;
  for (auto _ : state) {
    auto jacobian =
        kinematics::geometricJacobian(kinematics::forwardKinematics(ur5(), qs[i++ % kInputs]));
    benchmark::DoNotOptimize(jacobian);
  }
}
BENCHMARK(BM_Ur5Jacobian);

void BM_ComputeGoalConfigurationsCubicle(benchmark::State& state) {
  const auto limits = goalsets::jointLimitProfile("cubicle");
  std::vector<kinematics::Pose> poses;
  for (const auto& q : randomConfigurations()) poses.push_back(kinematics::flangePose(ur5(), q));
  std::size_t i = 0;
  for (auto _ : state) {
    auto set = goalsets::computeGoalConfigurations(ur5(), limits, {poses[i++ % kInputs]});
    benchmark::DoNotOptimize(set);
  }
}
BENCHMARK(BM_ComputeGoalConfigurationsCubicle);

}  // namespace

BENCHMARK_MAIN();
