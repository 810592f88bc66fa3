// Speed of the collision world on the two tasks. Run: build/benchmarks/bench_collision
// Configurations are drawn uniformly in [-pi, pi)^6 before timing (both valid and invalid
// ones: a planner's samples are like that), 4096 of them, cycled.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "multigoal/collision/distance_field.h"
#include "multigoal/core/random.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/tasks/task.h"

namespace {
using namespace multigoal;
using kinematics::Configuration;

constexpr std::size_t kInputs = 4096;

struct Fixture {
  explicit Fixture(const std::string& name)
      : task(tasks::task(name)),
        context(tasks::loadContext(task)),
        world(tasks::collisionWorld(task, context, 0)) {
    Random rng(1);
    for (std::size_t i = 0; i < kInputs; ++i) {
      Configuration q;
      for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-M_PI, M_PI);
      configurations.push_back(q);
    }
  }
  tasks::Task task;
  tasks::TaskContext context;
  collision::CollisionWorld world;
  std::vector<Configuration> configurations;
};

Fixture& fixture(const std::string& name) {
  static Fixture cubicle("cubicle");
  static Fixture vine("vine");
  return name == "cubicle" ? cubicle : vine;
}

void BM_IsValid(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  std::size_t i = 0;
  long valid = 0;
  for (auto _ : state) valid += f.world.isValid(f.configurations[i++ % kInputs]) ? 1 : 0;
  state.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_IsValid, cubicle, std::string("cubicle"));
BENCHMARK_CAPTURE(BM_IsValid, vine, std::string("vine"));

void BM_BodyDistances(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  std::size_t i = 0;
  for (auto _ : state) {
    auto d = f.world.bodyDistances(f.configurations[i++ % kInputs]);
    benchmark::DoNotOptimize(d);
  }
  state.counters["queries_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bodies"] = static_cast<double>(f.world.geometry().bodies.size());
}
BENCHMARK_CAPTURE(BM_BodyDistances, cubicle, std::string("cubicle"));
BENCHMARK_CAPTURE(BM_BodyDistances, vine, std::string("vine"));

// A planner's typical edge: from the query's start to its closest goal configuration.
void BM_MotionValidStartToClosestGoal(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  const auto goals = tasks::goalSet(f.task, f.context, 0).closest(f.task.queries[0].start, 1);
  const Configuration a = f.task.queries[0].start;
  const Configuration b = goals[0].q;
  for (auto _ : state) benchmark::DoNotOptimize(f.world.isMotionValid(a, b));
  state.counters["steps"] = f.world.motionSteps(a, b);
}
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, cubicle, std::string("cubicle"));
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, vine, std::string("vine"));

}  // namespace

// The optimiser's distances: the scene's field, built once per world, then every covering
// ball of the robot looked up at a configuration (what one check point of a trajectory costs).
void BM_DistanceFieldBuild(benchmark::State& state, const std::string& name) {
  const auto& f = fixture(name);
  for (auto _ : state) benchmark::DoNotOptimize(collision::distanceField(f.world));
}
BENCHMARK_CAPTURE(BM_DistanceFieldBuild, cubicle, std::string("cubicle"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceFieldBuild, vine, std::string("vine"))->Unit(benchmark::kMillisecond);

void BM_DistanceFieldAllBalls(benchmark::State& state, const std::string& name) {
  const auto& f = fixture(name);
  const collision::DistanceField field = collision::distanceField(f.world);
  const auto balls = collision::coveringSpheres(f.world.geometry(), 0.03);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto frames =
        kinematics::forwardKinematics(f.world.model(), f.configurations[i++ % kInputs]);
    double least = 1e9;
    for (const auto& b : balls) {
      Eigen::Vector3d g;
      least = std::min(
          least,
          field.distance(frames[static_cast<std::size_t>(b.link)] * b.centre_L, &g) - b.radius);
    }
    benchmark::DoNotOptimize(least);
  }
  state.counters["balls"] = static_cast<double>(balls.size());
}
BENCHMARK_CAPTURE(BM_DistanceFieldAllBalls, cubicle, std::string("cubicle"));
BENCHMARK_CAPTURE(BM_DistanceFieldAllBalls, vine, std::string("vine"));

BENCHMARK_MAIN();
