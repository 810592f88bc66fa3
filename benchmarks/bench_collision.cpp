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
        world(tasks::collisionWorld(task, context, 0)),
        spheres(world) {
    spheres.setChecker(collision::CollisionWorld::Checker::kSpheres);
    Random rng(1);
    for (std::size_t i = 0; i < kInputs; ++i) {
      Configuration q;
      for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-M_PI, M_PI);
      configurations.push_back(q);
    }
  }
  tasks::Task task;
  tasks::TaskContext context;
  collision::CollisionWorld world;    // FCL
  collision::CollisionWorld spheres;  // the SIMD sphere checker
  std::vector<Configuration> configurations;
  const collision::CollisionWorld& by(const std::string& checker) const {
    return checker == "spheres" ? spheres : world;
  }
};

Fixture& fixture(const std::string& name) {
  static Fixture cubicle("cubicle");
  static Fixture vine("vine");
  return name == "cubicle" ? cubicle : vine;
}

// One configuration per call, as a planner's extension asks.
void BM_IsValid(benchmark::State& state, const std::string& name, const std::string& checker) {
  Fixture& f = fixture(name);
  const collision::CollisionWorld& world = f.by(checker);
  std::size_t i = 0;
  long valid = 0;
  for (auto _ : state) valid += world.isValid(f.configurations[i++ % kInputs]) ? 1 : 0;
  state.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_IsValid, cubicle_fcl, std::string("cubicle"), std::string("fcl"));
BENCHMARK_CAPTURE(BM_IsValid, cubicle_spheres, std::string("cubicle"), std::string("spheres"));
BENCHMARK_CAPTURE(BM_IsValid, vine_fcl, std::string("vine"), std::string("fcl"));
BENCHMARK_CAPTURE(BM_IsValid, vine_spheres, std::string("vine"), std::string("spheres"));

// All 4096 configurations in one call: the sphere checker's lanes full.
void BM_AreValid(benchmark::State& state, const std::string& name, const std::string& checker) {
  Fixture& f = fixture(name);
  const collision::CollisionWorld& world = f.by(checker);
  std::vector<unsigned char> valid;
  std::size_t count = 0;
  for (auto _ : state) count += world.areValid(f.configurations, valid);
  const double checks = static_cast<double>(state.iterations()) * kInputs;
  state.counters["checks_per_s"] = benchmark::Counter(checks, benchmark::Counter::kIsRate);
  state.counters["valid_fraction"] = static_cast<double>(count) / checks;
  if (const auto* s = world.sphereChecker()) {
    const auto counts = world.sphereCounts();
    state.counters["uncertain"] =
        static_cast<double>(counts.uncertain) / static_cast<double>(counts.checks);
    state.counters["balls"] = static_cast<double>(s->ballCount());
    state.counters["lanes"] = static_cast<double>(s->lanes());
    state.counters["bytes"] = static_cast<double>(s->bytes());
    state.SetLabel(s->target());
  }
}
BENCHMARK_CAPTURE(BM_AreValid, cubicle_spheres, std::string("cubicle"), std::string("spheres"));
BENCHMARK_CAPTURE(BM_AreValid, vine_spheres, std::string("vine"), std::string("spheres"));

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
void BM_MotionValidStartToClosestGoal(benchmark::State& state, const std::string& name,
                                      const std::string& checker) {
  Fixture& f = fixture(name);
  const collision::CollisionWorld& world = f.by(checker);
  const auto goals = tasks::goalSet(f.task, f.context, 0).closest(f.task.queries[0].start, 1);
  const Configuration a = f.task.queries[0].start;
  const Configuration b = goals[0].q;
  bool valid = false;
  for (auto _ : state) benchmark::DoNotOptimize(valid = world.isMotionValid(a, b));
  state.counters["steps"] = world.motionSteps(a, b);
  state.counters["valid"] = valid ? 1 : 0;
}
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, cubicle_fcl, std::string("cubicle"),
                  std::string("fcl"));
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, cubicle_spheres, std::string("cubicle"),
                  std::string("spheres"));
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, vine_fcl, std::string("vine"),
                  std::string("fcl"));
BENCHMARK_CAPTURE(BM_MotionValidStartToClosestGoal, vine_spheres, std::string("vine"),
                  std::string("spheres"));

// A valid motion, so that every state is checked: from the start towards its closest goal
// configuration, as far as FCL says the straight motion is valid.
void BM_MotionValidAllStates(benchmark::State& state, const std::string& name,
                             const std::string& checker) {
  Fixture& f = fixture(name);
  const collision::CollisionWorld& world = f.by(checker);
  const auto goals = tasks::goalSet(f.task, f.context, 0).closest(f.task.queries[0].start, 1);
  const Configuration a = f.task.queries[0].start;
  Configuration b = goals[0].q;
  for (double t = 1.0; t > 0.01 && !f.world.isMotionValid(a, b); t *= 0.9) {
    b = a + t * (goals[0].q - a);
  }
  bool valid = false;
  for (auto _ : state) benchmark::DoNotOptimize(valid = world.isMotionValid(a, b));
  state.counters["steps"] = world.motionSteps(a, b);
  state.counters["valid"] = valid ? 1 : 0;
}
BENCHMARK_CAPTURE(BM_MotionValidAllStates, cubicle_fcl, std::string("cubicle"), std::string("fcl"));
BENCHMARK_CAPTURE(BM_MotionValidAllStates, cubicle_spheres, std::string("cubicle"),
                  std::string("spheres"));
BENCHMARK_CAPTURE(BM_MotionValidAllStates, vine_fcl, std::string("vine"), std::string("fcl"));
BENCHMARK_CAPTURE(BM_MotionValidAllStates, vine_spheres, std::string("vine"),
                  std::string("spheres"));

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
