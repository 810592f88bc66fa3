#include "multigoal/tasks/task.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"
#include "multigoal/goalsets/goal_region.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"
#include "multigoal/planners/plan.h"
#include "sanitized_build.h"
#include "scratch_dir.h"

namespace multigoal::tasks {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kData = MULTIGOAL_TEST_DATA_DIR;

TEST(CubicleTask, LoadsWithValidStartsAndGoalsThatReachTheirPoses) {
  const Task t = task("cubicle");
  ASSERT_EQ(t.queries.size(), 100u);
  ASSERT_EQ(t.scenes.size(), 1u);
  const TaskContext c = loadContext(t);
  std::size_t total = 0;
  for (std::size_t k = 0; k < t.queries.size(); ++k) {
    const auto world = collisionWorld(t, c, k);
    EXPECT_TRUE(world.isValid(t.queries[k].start)) << t.queries[k].id;
    const auto goals = goalSet(t, c, k);
    EXPECT_EQ(goals.size(), 256u) << "8 IK solutions x 32 equivalents, " << t.queries[k].id;
    total += goals.size();
    for (const auto& g : goals) {
      const Pose tcp = kinematics::flangePose(c.model, g.q) * c.tool.X_FT;
      ASSERT_LT(kinematics::translationError(tcp, t.queries[k].goal_poses[0].X_WT), 1e-9);
      ASSERT_LT(kinematics::rotationError(tcp, t.queries[k].goal_poses[0].X_WT), 1e-9);
    }
  }
  EXPECT_EQ(total, 25600u);
}

TEST(VineTask, LoadsWith303CutsOf80GoalsEachInsideTheirRegions) {
  const Task t = task("vine");
  ASSERT_EQ(t.queries.size(), 303u);
  const TaskContext c = loadContext(t);
  for (std::size_t k = 0; k < t.queries.size(); ++k) {
    const Query& q = t.queries[k];
    const auto world = collisionWorld(t, c, k);
    EXPECT_TRUE(world.isValid(q.start)) << q.id;
    ASSERT_EQ(q.goal_poses.size(), 5u);
    ASSERT_TRUE(q.has_region);
    goalsets::GoalRegion region;
    region.nominal = q.region.nominal;
    region.free_axis_W = q.region.free_axis_W;
    for (const auto& gp : q.goal_poses) EXPECT_TRUE(region.contains(gp.X_WT, 1e-7)) << q.id;
    const auto goals = goalSet(t, c, k);
    EXPECT_EQ(goals.size(), 80u) << "5 arm poses x 16 equivalents, " << q.id;
    for (const auto& g : goals) {
      // The cutter touches only the cane it cuts: every goal configuration is valid.
      EXPECT_TRUE(world.isValid(g.q)) << q.id;
      const Pose tcp = kinematics::flangePose(c.model, g.q) * c.tool.X_FT;
      const Pose& target = q.goal_poses[static_cast<std::size_t>(g.pose_index)].X_WT;
      ASSERT_LT(kinematics::translationError(tcp, target), 1e-9);
      ASSERT_LT(kinematics::rotationError(tcp, target), 1e-9);
    }
    // Each start after a vine's first is the previous cut's goal configuration.
    if (k > 0 && t.queries[k - 1].scene == q.scene) {
      const auto previous = goalSet(t, c, k - 1);
      double nearest = 1e9;
      for (const auto& g : previous) nearest = std::min(nearest, (g.q - q.start).norm());
      EXPECT_LT(nearest, 1e-8) << q.id;
    }
  }
}

// The vine generator plans each candidate cut (about 4 minutes for all 303), so the test
// regenerates the first 24 cuts: the generator draws the same numbers whatever the count, so
// they are the committed file's first 24, with the scenes they use. The sanitizer build takes
// the first 16, among which one candidate is still dropped as unreachable: instrumented, 24
// cuts took 223 s and 16 take 76 s.
TEST(TaskGenerators, RegenerateTheCommittedFilesBitIdentically) {
  EXPECT_EQ(formatTask(generateCubicleTask(1)), slurp(kData + "/tasks/cubicle.yaml"));
  EXPECT_NE(formatTask(generateCubicleTask(2)), formatTask(generateCubicleTask(1)));
  const std::size_t cuts = tests::kSanitizedBuild ? 16 : 24;
  const auto reach = planners::reachabilityWithin(200000);
  int unreachable = 0;
  auto counted = [&](const collision::CollisionWorld& world, const kinematics::Configuration& start,
                     const goalsets::GoalSet& goals) {
    const bool reached = reach.test(world, start, goals);
    unreachable += reached ? 0 : 1;
    return reached;
  };
  const Task head = generateVineTask(1, static_cast<int>(cuts), {counted, reach.description});
  EXPECT_GE(unreachable, 1) << "no candidate among the first " << cuts << " was unreachable";
  Task committed = task("vine");
  ASSERT_EQ(head.queries.size(), cuts);
  committed.queries.resize(cuts);
  committed.scenes.resize(static_cast<std::size_t>(committed.queries.back().scene) + 1);
  committed.source.clear();
  EXPECT_EQ(formatTask(head), formatTask(committed));
}

// Issue 34: the cubicle task with its starts over the whole joint range. The same seed draws the
// same cubicles (query ids alike); each start is a collision-free goal configuration of its
// start cubicle, now anywhere in the profile's range rather than in [-pi, pi).
TEST(TaskGenerators, TheWideCubicleTaskDrawsTheSameCubiclesWithStartsAnywhere) {
  const Task wide = generateCubicleTask(1, 100, CubicleStarts::kWholeRange);
  EXPECT_EQ(formatTask(wide), slurp(kData + "/tasks/cubicle-wide.yaml"));
  EXPECT_EQ(wide.name, "cubicle-wide");
  const Task cubicle = task("cubicle");
  ASSERT_EQ(wide.queries.size(), cubicle.queries.size());
  const TaskContext context = loadContext(wide);
  int outside = 0;
  for (std::size_t k = 0; k < wide.queries.size(); ++k) {
    const Query& q = wide.queries[k];
    EXPECT_EQ(q.id, cubicle.queries[k].id) << k;
    EXPECT_TRUE(q.goal_poses[0].X_WT.isApprox(cubicle.queries[k].goal_poses[0].X_WT, 0.0)) << k;
    EXPECT_TRUE(collisionWorld(wide, context, k).isValid(q.start)) << k;
    EXPECT_TRUE(context.limits.contains(q.start)) << k;
    outside += (q.start.array().abs() > M_PI).any() ? 1 : 0;
    // The start reaches the same tool pose as the cubicle task's start of that query.
    const Pose X_a = kinematics::flangePose(context.model, q.start);
    const Pose X_b = kinematics::flangePose(context.model, cubicle.queries[k].start);
    EXPECT_LT((X_a.translation() - X_b.translation()).norm(), 1e-6) << k;
  }
  EXPECT_EQ(outside, 98);  // of 100: the profile's range, not [-pi, pi)
}

TEST(TaskFiles, WriteThenLoadGivesTheSameTask) {
  const Task t = generateCubicleTask(5, 10);
  const auto path = multigoal::tests::scratchDir() / "task.yaml";
  writeTask(t, path.string());
  const Task back = loadTask(path.string());
  EXPECT_EQ(formatTask(back), formatTask(t));
  ASSERT_EQ(back.queries.size(), 10u);
  EXPECT_EQ(back.queries[3].start, t.queries[3].start);
  EXPECT_TRUE(back.queries[3].goal_poses[0].X_WT.isApprox(t.queries[3].goal_poses[0].X_WT, 0.0));
}

// Issue 15: a 50 MB task of 213,232 queries took 3.05 GB and 28 s to load (yaml-cpp's node
// tree, about 14 KB a query); the compact document behind YamlFile takes 307 MB and 9 s. Here
// a 10 MB task (the committed cubicle's queries repeated, 44,000 of them) loads in a child
// whose address space may grow by 256 MB, where yaml-cpp's tree needed about 600 MB.
// AddressSanitizer reserves terabytes of address space for its shadow: no limit there.
TEST(TaskFiles, ALargeTaskLoadsInLittleMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "address space limits do not apply under AddressSanitizer";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "address space limits do not apply under AddressSanitizer";
#endif
#endif
  Task big = task("cubicle");
  const std::vector<Query> queries = big.queries;
  big.queries.clear();
  while (big.queries.size() < 44000) {
    Query q = queries[big.queries.size() % queries.size()];
    q.id = "q" + std::to_string(big.queries.size());
    big.queries.push_back(q);
  }
  const auto path = multigoal::tests::scratchDir() / "big_task.yaml";
  writeTask(big, path.string());
  ASSERT_GT(std::filesystem::file_size(path), 10'000'000u);
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) +
                       (rlim_t{256} << 20);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit as{limit, limit};
    if (::setrlimit(RLIMIT_AS, &as) != 0) ::_exit(3);
    try {
      ::_exit(loadTask(path.string()).queries.size() == 44000 ? 0 : 1);
    } catch (...) {
      ::_exit(2);  // std::bad_alloc: the limit was reached
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  std::filesystem::remove(path);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: out of memory, 1: wrong query count, 3: no limit";
}

// Names from elsewhere (an imported scene's object ids, a directory's name) are data: quoted
// where YAML would read them otherwise, they come back as they were and add no structure.
TEST(TaskFiles, NamesThatLookLikeYamlComeBackAsNames) {
  Task t = generateCubicleTask(5, 2);
  const std::vector<std::string> names = {
      "x, shape: sphere, radius: 0.01, position: [5, 5, 5]}\n      - {id: y",
      "table, a",
      "we\"ird: #name",
      "back\\slash",
      "true",
      "0001",
      "",
      "tab\there",
      "-"};
  t.name = names[2];
  t.scenes[0].name = names[3];
  t.scenes[0].objects.resize(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    t.scenes[0].objects[i].id = names[i];
    t.scenes[0].objects[i].shape = collision::Shape::sphere(0.01);
  }
  t.queries[0].id = names[0];
  t.queries[0].allowed_contacts = {{names[1], names[4]}};
  t.generator = names[2];
  t.scenes.push_back(collision::Scene{"empty", {}});  // an imported scene may hold nothing
  const auto path = multigoal::tests::scratchDir() / "task_names.yaml";
  writeTask(t, path.string());
  const Task back = loadTask(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.name, t.name);
  EXPECT_EQ(back.scenes[0].name, t.scenes[0].name);
  ASSERT_EQ(back.scenes[0].objects.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(back.scenes[0].objects[i].id, names[i]);
  }
  EXPECT_EQ(back.queries[0].id, names[0]);
  EXPECT_EQ(back.queries[0].allowed_contacts, t.queries[0].allowed_contacts);
  EXPECT_EQ(back.generator, t.generator);
  ASSERT_EQ(back.scenes.size(), 2u);
  EXPECT_TRUE(back.scenes[1].objects.empty());
}

// A task may name its scene files (any format loadScene reads, relative to the task file)
// instead of holding the objects; writing it back holds them.
TEST(TaskFiles, ScenesMayBeFilesBesideTheTask) {
  const auto dir = multigoal::tests::scratchDir() / "task_scene_file";
  std::filesystem::create_directories(dir / "scenes");
  std::filesystem::copy_file(std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/two_boxes.yaml",
                             dir / "scenes" / "boxes.yaml");
  const std::string text =
      "name: files\nrobot: ur5\ntool: gripper\nprofile: full\n"
      "scenes:\n  - {file: scenes/boxes.yaml}\n  - {file: scenes/boxes.yaml, name: again}\n"
      "queries:\n  - id: a\n    scene: 1\n    start: [0.9, -1.6, 1.6, -1.57, -1.57, 0]\n"
      "    goal:\n      poses:\n        - {position: [0.35, -0.35, 0.25], orientation: [0, 1, 0, "
      "0]}\n";
  std::ofstream((dir / "task.yaml").string()) << text;
  const Task t = loadTask((dir / "task.yaml").string());
  const collision::Scene direct =
      collision::loadScene(std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/two_boxes.yaml");
  ASSERT_EQ(t.scenes.size(), 2u);
  EXPECT_EQ(t.scenes[0].name, "two_boxes");
  EXPECT_EQ(t.scenes[1].name, "again");
  ASSERT_EQ(t.scenes[1].objects.size(), direct.objects.size());
  for (std::size_t i = 0; i < direct.objects.size(); ++i) {
    EXPECT_EQ(t.scenes[1].objects[i].id, direct.objects[i].id);
    EXPECT_TRUE(t.scenes[1].objects[i].X_WS.isApprox(direct.objects[i].X_WS));
  }
  EXPECT_TRUE(collisionWorld(t, loadContext(t), 0).isValid(t.queries[0].start));

  std::ofstream((dir / "bad.yaml").string())
      << std::string(text).replace(text.find("scenes/boxes.yaml"), 17, "scenes/none.yaml");
  try {
    loadTask((dir / "bad.yaml").string());
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    // The task, its line and the entry, then the scene file's own error.
    const std::string expected =
        (dir / "bad.yaml").string() + ":6: scenes[0].file 'scenes/none.yaml': ";
    EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(TaskFiles, BadInputNamesFileLineQueryAndProblem) {
  const std::string good = slurp(kData + "/tasks/cubicle.yaml");
  struct Case {
    const char* name;
    std::string from, to;
    const char* message;
  };
  const Case cases[] = {
      {"scene", "    scene: 0\n    start: [0.959131875", "    scene: 4\n    start: [0.959131875",
       "query '0:I->B'.scene: no scene 4 (the task has 1)"},
      {"start",
       "start: [0.959131875, -2.219173262, -2.101649917, 1.179230525, 0.611664452, 1.570796327]",
       "start: [0.959131875, -2.219173262]", "query '0:I->B'.start: expected 6 numbers, got 2"},
      {"nan", "start: [0.959131875,", "start: [nan,",
       "query '0:I->B'.start[0]: expected a finite angle, got 'nan'"},
      {"radius", "size: [0.37, 0.83, 0.02], position: [0.585, 0, -0.2]",
       "size: [0.37, -0.83, 0.02], position: [0.585, 0, -0.2]",
       "scenes[0].object 'shelf_board_0'.size: box sizes must be positive"},
      // Sizes and places beyond a kilometre (1e155 crashed FCL's tree).
      {"huge", "size: [0.3, 0.3, 0.6], position: [0, 0, -0.301]",
       "size: [1e200, 1e200, 1e200], position: [0, 0, -0.301]",
       "scenes[0].object 'pedestal'.size: box sizes beyond 1000 m"},
      {"far", "size: [0.3, 0.3, 0.6], position: [0, 0, -0.301]",
       "size: [0.3, 0.3, 0.6], position: [0, 0, -1e160]",
       "scenes[0].object 'pedestal'.position: coordinates beyond 1000 m"},
  };
  for (const auto& c : cases) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.name;
    text.replace(at, c.from.size(), c.to);
    const auto path =
        multigoal::tests::scratchDir() / (std::string("bad_task_") + c.name + ".yaml");
    std::ofstream(path) << text;
    try {
      loadTask(path.string());
      ADD_FAILURE() << c.name << ": no error";
    } catch (const DataError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << message;
      EXPECT_NE(message.find(c.message), std::string::npos) << c.name << ": " << message;
    }
  }
}

// Loads `text` as a task file and expects its one-line refusal at `line` with `message` in it.
void expectRefusedAt(const std::string& text, const std::string& name, long line,
                     const std::string& message) {
  const auto path = multigoal::tests::scratchDir() / name;
  std::ofstream(path) << text;
  try {
    loadTask(path.string());
    ADD_FAILURE() << name << ": no error";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(":" + std::to_string(line) + ": "), std::string::npos) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

// A goal region turns the tool about its own y axis (the continuous optimiser keeps that axis
// along the free axis): a free axis off it is refused at its line, not optimised to a wrong end.
TEST(TaskFiles, AGoalRegionsFreeAxisIsTheToolsYAxis) {
  std::string text = slurp(kData + "/tasks/vine.yaml");
  const std::string from = "free_axis: [0.981232689, 0.188152555, 0.042202213]";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  const auto line = std::count(text.begin(), text.begin() + static_cast<long>(at), '\n') + 1;
  text.replace(at, from.size(), "free_axis: [0, 0, 1]");
  expectRefusedAt(text, "bad_region.yaml", line,
                  ".goal.region.free_axis: not the region pose's tool y axis");
}

// Issue 32: a goal pose given twice was expanded twice (1,536 configurations from one pose
// given three times): refused at its line.
TEST(TaskFiles, ARepeatedGoalPoseIsRefused) {
  std::string text = slurp(kData + "/tasks/cubicle.yaml");
  const auto poses = text.find("      poses:\n");
  ASSERT_NE(poses, std::string::npos);
  const auto first = poses + std::string("      poses:\n").size();
  const std::string pose = text.substr(first, text.find('\n', first) + 1 - first);
  text.insert(first + pose.size(), pose);
  const auto line = std::count(text.begin(), text.begin() + static_cast<long>(first), '\n') + 2;
  expectRefusedAt(text, "pose_twice.yaml", line,
                  "goal pose 1 repeats goal pose 0 (the same pose and IK branch)");
}

// Issue 32: a goal pose given beside its query's region is refused at the region's line (the
// continuous optimiser would end at it, off the region); the committed vine's poses all lie on
// theirs (VineTask above).
TEST(TaskFiles, AGoalPoseOffItsRegionIsRefused) {
  std::string text = slurp(kData + "/tasks/vine.yaml");
  const std::string key = "      region: {position: [";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const auto line = std::count(text.begin(), text.begin() + static_cast<long>(at), '\n') + 1;
  text.insert(at + key.size(), "5");  // the region's x, 5 m further (or more) away
  expectRefusedAt(text, "region_away.yaml", line,
                  ".goal.region: goal pose 0 is not on the goal region (");
}

}  // namespace
}  // namespace multigoal::tasks
