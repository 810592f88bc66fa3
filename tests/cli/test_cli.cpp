// The `multigoal` command end to end: output format, and one-line errors with exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"
#include "scratch_dir.h"

namespace {

struct Result {
  int code;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run(const std::string& args) {
  // ctest runs tests in parallel: each run gets files of its own.
  static int counter = 0;
  const auto dir = multigoal::tests::scratchDir();
  const std::string stem = "cli_" + std::to_string(counter++);
  const std::string out = (dir / (stem + ".out")).string();
  const std::string err = (dir / (stem + ".err")).string();
  const std::string command = std::string(MULTIGOAL_EXE) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  Result result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// A pose the UR5 reaches with 8 solutions (from FK of a well-conditioned configuration).
const char* kPose = "--pose -0.4 0.3 0.45 0 1 0 0";

// `--version`: the version and the data directory the command reads ($MULTIGOAL_DATA_DIR, set by
// ctest to the source tree's data/).
TEST(CliVersion, PrintsTheVersionAndTheDataDirectory) {
  const Result r = run("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            std::string("multigoal 0.1.0\ndata: ") + std::getenv("MULTIGOAL_DATA_DIR") + "\n");
  EXPECT_EQ(r.err, "");
}

// A data directory that is not one, or holds no robots: one line naming it, exit code 3.
TEST(CliDataDirectory, NamesADataDirectoryThatIsNotOneOrHoldsNoRobots) {
  const std::string data = std::getenv("MULTIGOAL_DATA_DIR");
  const auto empty = multigoal::tests::scratchDir() / "cli_empty_data";
  std::filesystem::create_directories(empty);
  const std::string file = (empty / "a_file").string();
  std::ofstream(file) << "x";
  ::setenv("MULTIGOAL_DATA_DIR", file.c_str(), 1);
  const Result not_a_directory = run(std::string("ik --robot ur5 ") + kPose);
  ::setenv("MULTIGOAL_DATA_DIR", empty.c_str(), 1);
  const Result no_robots = run(std::string("ik --robot ur5 ") + kPose);
  ::setenv("MULTIGOAL_DATA_DIR", data.c_str(), 1);
  std::filesystem::remove_all(empty);
  EXPECT_EQ(not_a_directory.code, 3);
  EXPECT_EQ(not_a_directory.err,
            "multigoal ik: error: MULTIGOAL_DATA_DIR=" + file + " is not a directory\n");
  EXPECT_EQ(no_robots.code, 3);
  EXPECT_EQ(no_robots.err, "multigoal ik: error: unknown robot 'ur5' (known: none in " +
                               (empty / "robots").string() + ")\n");
  EXPECT_EQ(not_a_directory.out + no_robots.out, "");
}

TEST(CliIk, PrintsOneRowPerSolutionThatReachesThePose) {
  const Result r = run(std::string("ik --robot ur5 ") + kPose);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0], "ik_index,q1,q2,q3,q4,q5,q6");
  const auto ur5 = multigoal::kinematics::urModel("ur5");
  const auto target =
      multigoal::kinematics::poseFromPositionQuaternion(-0.4, 0.3, 0.45, 0, 1, 0, 0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::stringstream s(rows[i]);
    std::string cell;
    std::getline(s, cell, ',');
    multigoal::kinematics::Configuration q;
    for (int j = 0; j < 6; ++j) {
      std::getline(s, cell, ',');
      q[j] = std::stod(cell);
    }
    // 12 significant digits in the CSV: the pose is reproduced to about 1e-11.
    EXPECT_LT(
        multigoal::kinematics::translationError(multigoal::kinematics::flangePose(ur5, q), target),
        1e-10);
  }
}

TEST(CliGoals, CubicleProfileGives256RowsAndRanksWithAStart) {
  Result r = run(std::string("goals --robot ur5 --profile cubicle ") + kPose);
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = lines(r.out);
  EXPECT_EQ(rows.size(), 257u);
  EXPECT_EQ(rows[0], "ik_index,equivalent_index,q1,q2,q3,q4,q5,q6");

  r = run(std::string("goals --limits cubicle ") + kPose +
          " --start 0 -1.57 1.57 -1.57 -1.57 0 --select closest --count 5");
  ASSERT_EQ(r.code, 0) << r.err;
  rows = lines(r.out);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], "ik_index,equivalent_index,q1,q2,q3,q4,q5,q6,distance,rank");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].substr(rows[i].rfind(',') + 1), std::to_string(i));
  }
  const Result a =
      run(std::string("goals --profile vine ") + kPose + " --select random --goals 4 --seed 9");
  // The names before 2026-12-24 (--limits, --count) still read, for one release.
  const Result b =
      run(std::string("goals --limits vine ") + kPose + " --select random --count 4 --seed 9");
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(lines(a.out).size(), 5u);
}

struct BadInput {
  const char* name;
  const char* args;
  int code;
  const char* message;  // the whole stderr line
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineErrorAndExitCode) {
  const BadInput& c = GetParam();
  // OUT in the arguments is a path in the scratch folder, which a refused command leaves alone.
  const std::string out = (multigoal::tests::scratchDir() / "out").string();
  std::string args = c.args;
  if (const auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, out);
  const Result r = run(args);
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_EQ(r.err, std::string(c.message) + "\n");
  EXPECT_EQ(r.out, "") << "nothing half-written on stdout";
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written to --out";
}

const BadInput kBadInputs[] = {
    {"WrongCount", "ik --pose 0.4 0.3 0.45 0 1 0", 2,
     "multigoal ik: error: --pose: expected 7 numbers (X Y Z QW QX QY QZ), got 6"},
    {"NotANumber", "ik --pose 0.4 abc 0.45 0 1 0 0", 2,
     "multigoal ik: error: --pose: value 2 'abc' is not a number"},
    {"NaN", "ik --pose 0.4 0.3 nan 0 1 0 0", 2,
     "multigoal ik: error: --pose: value 3 'nan' is NaN"},
    {"Infinity", "ik --pose 0.4 0.3 0.45 inf 1 0 0", 2,
     "multigoal ik: error: --pose: value 4 'inf' is infinite"},
    {"ZeroQuaternion", "ik --pose 0.4 0.3 0.45 0 0 0 0", 2,
     "multigoal ik: error: --pose: the quaternion QW QX QY QZ is zero"},
    {"UnknownRobot", "ik --robot ur7 --pose 0.4 0.3 0.45 0 1 0 0", 3,
     "multigoal ik: error: unknown robot 'ur7' (known: ur10, ur10e, ur16e, ur3, ur3e, ur5, "
     "ur5e)"},
    {"UnknownProfile", "goals --limits elbow --pose 0.4 0.3 0.45 0 1 0 0", 3,
     "multigoal goals: error: unknown profile 'elbow' (known: cubicle, full, vine)"},
    {"Unreachable", "ik --pose 3 0 0 1 0 0 0", 1, "multigoal ik: pose unreachable"},
    {"UnreachableGoals", "goals --pose 3 0 0 1 0 0 0", 1,
     "multigoal goals: pose unreachable within profile 'full'"},
    {"StartWrongCount", "goals --pose 0.4 0.3 0.45 0 1 0 0 --start 1 2 3", 2,
     "multigoal goals: error: --start: expected 6 numbers (Q1 Q2 Q3 Q4 Q5 Q6, radians), got 3"},
    {"ClosestWithoutStart", "goals --pose 0.4 0.3 0.45 0 1 0 0 --select closest", 2,
     "multigoal goals: error: --select closest needs --start"},
    {"BadCount", "goals --pose 0.4 0.3 0.45 0 1 0 0 --select random --goals 0", 2,
     "multigoal goals: error: --goals: '0' is not an integer >= 1 or 'all'"},
    {"BadSelection", "goals --pose 0.4 0.3 0.45 0 1 0 0 --select best", 2,
     "multigoal goals: error: --select: 'best' is not one of closest, random, all"},
    {"MissingPose", "ik", 2, "multigoal ik: error: --pose is required (see --help)"},
    // Numbers that would overflow or mean nothing physically (issue 15's reproductions).
    {"PositionBeyondAKilometre", "ik --pose 1e300 0.3 0.45 0 1 0 0", 2,
     "multigoal ik: error: --pose: value 1 '1e300' is beyond 1000 m"},
    {"StartBeyond100Rad", "goals --pose 0.4 0.3 0.45 0 1 0 0 --start 1e300 0 0 0 0 0", 2,
     "multigoal goals: error: --start: value 1 '1e300' is beyond 100 rad"},
    {"Q6NaN", "ik --pose 0.4 0.3 0.45 0 1 0 0 --q6 nan", 2,
     "multigoal ik: error: --q6: not a finite angle"},
    {"Q6Infinite", "goals --pose 0.4 0.3 0.45 0 1 0 0 --q6 inf", 2,
     "multigoal goals: error: --q6: not a finite angle"},
    {"CheckWrongCount", "check --task cubicle --config 1 2 3", 2,
     "multigoal check: error: --config: expected 6 numbers (Q1 Q2 Q3 Q4 Q5 Q6, radians), got 3"},
    {"CheckQueryOutOfRange", "check --task vine --query 303 --config 0 -1 1 0 0 0", 2,
     "multigoal check: error: --query: '303' is not a query index in 0..302"},
    {"UnknownTask", "task --task kitchen", 3,
     "multigoal task: error: unknown task 'kitchen' (known: cubicle, cubicle-wide, vine)"},
    {"PlanUnknownPlanner", "plan --task cubicle --planner RRT# --iterations 10 --out OUT", 2,
     "multigoal plan: error: --planner: unknown planner 'RRT#' (known: RRTConnect*+S, "
     "RRTConnect*, RRTConnect+S, MRRTConnect+S, RRTConnect, RRT*, InformedRRT*, BIT*, ABIT*, "
     "AIT*, LBTRRT, optimiser-discrete, optimiser-continuous, optimiser-discrete-nlopt, "
     "optimiser-continuous-nlopt, optimiser-discrete-nlopt-auglag, "
     "optimiser-continuous-nlopt-auglag, optimiser-discrete-ceres, hybrid-discrete, "
     "hybrid-continuous, hybrid-discrete-nlopt, hybrid-continuous-nlopt, "
     "hybrid-discrete-nlopt-auglag, hybrid-continuous-nlopt-auglag, hybrid-discrete-ceres)"},
    {"PlanNoGoals", "plan --task cubicle --goals 0 --iterations 10 --out OUT", 2,
     "multigoal plan: error: --goals: '0' is not an integer >= 1 or 'all'"},
    {"PlanQueryOutOfRange", "plan --task cubicle --query 100 --iterations 10 --out OUT", 2,
     "multigoal plan: error: --query: '100' is not a query index in 0..99"},
    {"PlanTwoBudgets", "plan --task cubicle --time 1 --iterations 10 --out OUT", 2,
     "multigoal plan: error: --time and --iterations: give one budget, not both"},
    {"PlanHugeTime", "plan --task cubicle --time 1e10 --out OUT", 2,
     "multigoal plan: error: --time: '1e10' is more than the longest budget, 1e6 s"},
    {"OptimiseUnknownBackend", "optimise --task cubicle --backend snopt --out OUT", 2,
     "multigoal optimise: error: --backend: 'snopt' is not one of ipopt, nlopt, nlopt-auglag, "
     "ceres"},
    {"OptimiseCeresContinuous",
     "optimise --task cubicle --backend ceres --mode continuous --out OUT", 2,
     "multigoal optimise: error: --backend ceres solves the discrete mode only (its end point is "
     "fixed)"},
    {"OptimiseBadMode", "optimise --task cubicle --mode sliding --out OUT", 2,
     "multigoal optimise: error: --mode: 'sliding' is not one of discrete, continuous"},
    {"OptimiseNoGoals", "optimise --task vine --goals 0 --out OUT", 2,
     "multigoal optimise: error: --goals: '0' is not an integer >= 1 or 'all'"},
    {"GenerateUnknownKind", "generate-task --kind forest --out OUT", 2,
     "multigoal generate-task: error: --kind: 'forest' is not one of cubicle, cubicle-wide, vine"},
    {"TimeBadScale", "time --path /nonexistent.csv --velocity-scale 0", 2,
     "multigoal time: error: --velocity-scale: '0' is not a positive number"},
};

INSTANTIATE_TEST_SUITE_P(All, CliBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& param_info) {
                           return std::string(param_info.param.name);
                         });

// A quaternion whose norm overflows a double is the same rotation as its scaled copy.
TEST(CliIk, AQuaternionNearTheLargestDoubleIsNormalisedNotDropped) {
  const Result huge = run("ik --pose 0.45 0.25 0.35 1e308 1e308 1e308 1e308");
  const Result unit = run("ik --pose 0.45 0.25 0.35 0.5 0.5 0.5 0.5");
  ASSERT_EQ(huge.code, 0) << huge.err;
  EXPECT_EQ(huge.out, unit.out);
}

TEST(CliCheck, ValidAndInvalidConfigurationsNameTheBodies) {
  Result r = run("check --task cubicle --config 0 -1.5708 1.5708 -1.5708 -1.5708 0");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "valid\n");
  r = run("check --task cubicle --config 0 0 3.14159 0 0 0");  // elbow folded onto the shoulder
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out.rfind("invalid: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("shoulder - wrist1 (self)"), std::string::npos) << r.out;
  r = run("check --task vine --query 5 --config 0 0.5 0 0 0 0");
  EXPECT_EQ(r.code, 1);
  // Moving bodies are checked grown by 5 mm, the base (which never moves) as it is: the upper
  // arm passing 9.8 mm from it is clear.
  EXPECT_EQ(r.out, "invalid: joint 2 outside limits; upper_arm - wall\n");
  // The exact checker gives the same answer.
  r = run("check --task vine --query 5 --checker fcl --config 0 0.5 0 0 0 0");
  EXPECT_EQ(r.out, "invalid: joint 2 outside limits; upper_arm - wall\n");
}

TEST(CliTask, SummaryAndAStartInCollision) {
  Result r = run("task --task cubicle");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 103u);
  EXPECT_EQ(rows[1], "query,id,scene,goal_poses,goal_configurations,collision_free");
  EXPECT_EQ(rows.back().rfind("total: 25600 goal configurations", 0), 0u) << rows.back();

  // The same task with its first start reaching into the shelf's walls.
  std::ifstream in(std::string(MULTIGOAL_TEST_DATA_DIR) + "/tasks/cubicle.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from =
      "start: [0.959131875, -2.219173262, -2.101649917, 1.179230525, 0.611664452, 1.570796327]";
  text.replace(text.find(from), from.size(), "start: [3.14159, -0.8, 0.8, -1.5, 0, 0]");
  const auto path = multigoal::tests::scratchDir() / "cli_task.yaml";
  std::ofstream(path) << text;
  r = run("task --task " + path.string());
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "multigoal task: error: " + path.string() +
                       ": query '0:I->B': start configuration is invalid: wrist1 - shelf_wall_2; "
                       "wrist2 - shelf_wall_2; wrist3 - shelf_wall_2; gripper_palm - shelf_back; "
                       "gripper_finger_left - shelf_back\n");
  EXPECT_EQ(r.out, "");
}

TEST(CliGenerateTask, WritesTheCommittedFileAndNothingOnFailure) {
  const auto path = multigoal::tests::scratchDir() / "cli_gen.yaml";
  const Result r = run("generate-task --kind cubicle --seed 1 --out " + path.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(path.string()),
            slurp(std::string(MULTIGOAL_TEST_DATA_DIR) + "/tasks/cubicle.yaml"));
  std::filesystem::remove(path);
  const Result bad = run("generate-task --kind cubicle --seed -3 --out " + path.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(std::filesystem::exists(path));
}

std::string writeFile(const std::string& name, const std::string& content) {
  const auto path = multigoal::tests::scratchDir() / ("cli_" + name);
  std::ofstream(path) << content;
  return path.string();
}

TEST(CliTime, BothParameterisationsAndTheSampledTrajectory) {
  // A single-joint move of 6.2 rad (never wrapped) at the UR5's pi rad/s and 1.4 rad/s^2:
  // a triangle of 2 sqrt(6.2 / 1.4) = 4.208834 s for both parameterisations.
  const std::string path =
      writeFile("path.csv", "q1,q2,q3,q4,q5,q6\n-3.1,0,0,0,0,0\n3.1,0,0,0,0,0\n");
  const Result r = run("time --path " + path + " --rate 50");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("time_optimal_s: 4.208834\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stop_at_waypoints_s: 4.208834\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("samples: 212\n"), std::string::npos) << "0..4.2 s at 50 Hz, the end";
  EXPECT_NE(r.out.find("collision_check: none (give --task to check the motion)\n"),
            std::string::npos)
      << r.out;
  // Halving the acceleration limit: 2 sqrt(6.2 / 0.7) s.
  const Result half = run("time --path " + path + " --acceleration-scale 0.5");
  EXPECT_NE(half.out.find("time_optimal_s: 5.952190\n"), std::string::npos) << half.out;
}

// Issue 15: a deviation of 1e-18 gave 2.399 s and 153 rad/s^2 against 1.4 on this path; the
// time now converges to stopping at the waypoint (3.380617 s) as the deviation goes to 0.
TEST(CliTime, VanishingDeviationGivesTheStopAtWaypointsTime) {
  const std::string path = writeFile(
      "corner.csv", "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n1,0.5,-0.5,0.2,0,1\n1.5,1,0,0,0,0\n");
  for (const char* d : {"1e-18", "0"}) {
    const Result r = run("time --path " + path + " --deviation " + d);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("time_optimal_s: 3.380617\n"), std::string::npos) << d << r.out;
  }
  const Result blended = run("time --path " + path + " --deviation 0.1");
  EXPECT_NE(blended.out.find("time_optimal_s: 3.232361\n"), std::string::npos) << blended.out;
  const Result many = run("time --path " + path + " --rate 1e9");
  EXPECT_EQ(many.code, 2);
  EXPECT_EQ(many.out, "");
  EXPECT_EQ(many.err,
            "multigoal time: error: sampling 3.232361 s at 1000000000.000000 Hz gives more than "
            "1000000 samples\n");
  const Result slow = run("time --path " + path + " --velocity-scale 1e-300");
  EXPECT_EQ(slow.code, 2);
  EXPECT_EQ(slow.err,
            "multigoal time: error: --velocity-scale: '1e-300' puts a joint's velocity limit "
            "outside [1e-6, 1e6] rad/s\n");
}

// Issue 15, item 9: each failure in its exit class, naming what and where.
TEST(CliErrors, ExitClassesNameTheFileAndTheReason) {
  const std::string data = MULTIGOAL_TEST_DATA_DIR;
  const std::string cubicle = slurp(data + "/tasks/cubicle.yaml");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = cubicle;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  // No goal pose of a query can be reached: exit 1, the class of an unreachable pose.
  const std::string far = writeFile(
      "far.yaml", replaced("- {position: [0.575, 0, 0.64]", "- {position: [5.575, 0, 0.64]"));
  Result r = run("plan --task " + far + " --query 0 --iterations 10 --out " + far + ".d");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "multigoal plan: " + far +
                       ": query '0:I->B': none of its 1 goal poses is reachable (no IK solution "
                       "within the profile)\n");
  EXPECT_EQ(r.out, "");
  // A tool body named like a robot body, a profile that leaves a joint no range: both files.
  std::string clash = slurp(data + "/tools/gripper.yaml");
  clash.replace(clash.find("name: gripper_palm"), 18, "name: base");
  const std::string tool = writeFile("clash_tool.yaml", clash);
  const std::string profile = writeFile("empty_profile.yaml",
                                        "name: none\nlower: [7, -2*pi, -pi, -2*pi, -2*pi, -2*pi]\n"
                                        "upper: [8, 2*pi, pi, 2*pi, 2*pi, 2*pi]\n");
  const std::pair<std::string, std::string> combinations[] = {
      {"tool: gripper", ": tool " + tool +
                            ": tool 'gripper' body 'base' has the name of a robot "
                            "body\n"},
      {"profile: cubicle",
       ": profile " + profile + ": profile 'none' and robot 'ur5' leave joint 1 no range\n"},
  };
  for (const auto& [line, message] : combinations) {
    const std::string key = line.substr(0, line.find(':'));
    const std::string file = key == "tool" ? tool : profile;
    const std::string task = writeFile("with_" + key + ".yaml", replaced(line, key + ": " + file));
    r = run("task --task " + task);
    EXPECT_EQ(r.code, 3) << key;
    EXPECT_EQ(r.err, "multigoal task: error: " + task + message);
  }
  // An output directory that cannot be made: the path and the system's reason, exit 3.
  r = run("plan --task cubicle --query 0 --iterations 10 --out " + tool + "/sub");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "multigoal plan: error: " + tool + "/sub: Not a directory\n");
  r = run("plan --task cubicle --query 0 --iterations 10 --out ''");
  EXPECT_EQ(r.code, 3) << r.err;
  // A repeated key in a task file.
  const std::string twice =
      writeFile("twice.yaml", replaced("robot: ur5\n", "robot: ur5\nrobot: ur10\n"));
  r = run("task --task " + twice);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err,
            "multigoal task: error: " + twice + ":5: key 'robot' is repeated (first on line 4)\n");
}

TEST(CliTime, BadPathFiles) {
  struct Case {
    const char* name;
    const char* content;
    const char* message;  // after the path
  };
  const Case cases[] = {
      {"cols.csv", "1,2,3\n", ":1: expected 6 columns, got 3"},
      {"nan.csv", "1,2,3,4,5,nan\n1,2,3,4,5,6\n", ":1: column 6: 'nan' is not a finite number"},
      {"one.csv", "q1,q2,q3,q4,q5,q6\n1,2,3,4,5,6\n",
       ": a path needs at least two waypoints, got 1"},
      {"same.csv", "1,2,3,4,5,6\n1,2,3,4,5,6\n", ": every waypoint is the same; nothing to time"},
      // 1e200 rad made the path's length infinite: "internal error" (exit 4) before.
      {"far.csv", "0,0,0,0,0,0\n1e200,0,0,0,0,0\n", ":2: column 1: '1e200' is beyond 100 rad"},
  };
  for (const auto& c : cases) {
    const std::string path = writeFile(c.name, c.content);
    const Result r = run("time --path " + path);
    EXPECT_NE(r.code, 0) << c.name;
    EXPECT_EQ(r.err, "multigoal time: error: " + path + c.message + "\n") << c.name;
    EXPECT_EQ(r.out, "");
  }
  // A byte order mark (spreadsheets write one) is accepted, not an invisible bad number.
  const std::string bom =
      writeFile("bom.csv", "\xEF\xBB\xBFq1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n1,0,0,0,0,0\n");
  const Result with_bom = run("time --path " + bom);
  EXPECT_EQ(with_bom.code, 0) << with_bom.err;
  EXPECT_NE(with_bom.out.find("waypoints: 2 "), std::string::npos) << with_bom.out;
  const std::string ok = writeFile("ok.csv", "0,0,0,0,0,0\n1,0,0,0,0,0\n");
  EXPECT_EQ(run("time --path " + ok + " --rate -5").err,
            "multigoal time: error: --rate: '-5' is not a positive number\n");
  EXPECT_EQ(run("time --path " + ok + " --out x.csv").err,
            "multigoal time: error: --out needs --rate\n");
  EXPECT_EQ(run("time --path " + ok + " --rate 5 --out x.csv").err,
            "multigoal time: error: --out needs --task: a trajectory handed out is checked "
            "against a world\n");
}

// Issue 32: the trajectory handed out is the checked one. Cubicle query 5's planned path (2,000
// iterations, seed 1) is clear, but one of its 0.1 rad corner blends touches the scene; with
// --task that blend is shrunk and the motion written is clear (and slower). A path through the
// shelf is refused, and nothing is written.
TEST(CliTime, WithATaskTheTrajectoryIsCheckedAndItsTouchingBlendShrunk) {
  const auto dir = multigoal::tests::scratchDir() / "cli_time_checked";
  const Result planned =
      run("plan --task cubicle --query 5 --goals 32 --iterations 2000 --seed 1 "
          "--out " +
          dir.string());
  ASSERT_EQ(planned.code, 0) << planned.err;
  const std::string path = (dir / "path.csv").string();
  const std::string out = (dir / "trajectory.csv").string();
  const Result r = run("time --task cubicle --query 5 --path " + path + " --rate 500 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("time_optimal_s: 6.829926\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collision_check: clear (exact, cubicle query 5), 1 blends shrunk, 0 "
                       "corners passed at rest\n"),
            std::string::npos)
      << r.out;
  const auto rows = lines(slurp(out));
  EXPECT_EQ(rows.size(), 1u + 3416u) << "header, then 0..6.830 s at 500 Hz and the end";
  // Unchecked, the same path takes 6.685 s (the blend that touches is the faster one).
  const Result unchecked = run("time --path " + path);
  EXPECT_NE(unchecked.out.find("time_optimal_s: 6.685352\n"), std::string::npos) << unchecked.out;
  // A path into the shelf (its last waypoint has the arm through shelf board 1) is not timed.
  const std::string through = writeFile("through_shelf.csv", "0,0,0,0,0,0\n3.14,0,0,0,0,0\n");
  const std::string none = (dir / "none.csv").string();
  const Result refused =
      run("time --task cubicle --query 0 --path " + through + " --rate 10 --out " + none);
  EXPECT_EQ(refused.code, 3) << refused.err;
  EXPECT_NE(refused.err.find(": the path is in collision in query 0 of cubicle: "),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(none));
}

TEST(CliPlan, WritesPathAndSummaryOrReportsNoPath) {
  const auto dir = multigoal::tests::scratchDir() / "cli_plan";
  Result r =
      run("plan --task cubicle --query 3 --goals 8 --select random --iterations 1500 "
          "--seed 2 --out " +
          dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = slurp((dir / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"solved\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"goals\": 8"), std::string::npos);
  EXPECT_NE(summary.find("\"ik_index\""), std::string::npos);
  const auto rows = lines(slurp((dir / "path.csv").string()));
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[0], "q1,q2,q3,q4,q5,q6");
  // Beside them the timed motion as a JointTrajectory: the UR joints' names, one point per
  // 1/100 s and the last at the end, as many as the summary says; its duration is the one
  // `time` gives the same path in the same query's world (a second road to it).
  const std::string yaml = slurp((dir / "trajectory.yaml").string());
  EXPECT_EQ(yaml.rfind("header:\n", 0), 0u) << yaml.substr(0, 200);
  EXPECT_NE(yaml.find("joint_names:\n- 'shoulder_pan_joint'\n- 'shoulder_lift_joint'\n"),
            std::string::npos);
  const auto number = [&](const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    return at == std::string::npos ? -1.0 : std::stod(text.substr(at + key.size()));
  };
  std::size_t points = 0;
  for (auto at = yaml.find("- positions:"); at != std::string::npos;
       at = yaml.find("- positions:", at + 1)) {
    ++points;
  }
  EXPECT_EQ(static_cast<double>(points), number(summary, "\"points\": "));
  const double execution = number(summary, "\"execution_time\": ");
  EXPECT_GT(execution, 0.5);
  EXPECT_NEAR(static_cast<double>(points), std::ceil(execution * 100.0) + 1.0, 1.0);
  const Result timed = run("time --task cubicle --query 3 --path " + (dir / "path.csv").string());
  ASSERT_EQ(timed.code, 0) << timed.err;
  EXPECT_NEAR(number(timed.out, "time_optimal_s: "), execution, 1e-6) << timed.out;
  // One iteration cannot find a path: a status with its own exit code, not a crash. Rerun into
  // the same directory, the solved run's path.csv does not stay beside the no_path summary.
  r = run("plan --task cubicle --query 3 --goals 8 --iterations 1 --out " + dir.string());
  EXPECT_EQ(r.code, 5) << r.err;
  // No result on stdout; the one line that says so on stderr (issue 32).
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("multigoal plan: no path (", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(slurp((dir / "summary.json").string()).find("\"status\": \"no_path\""),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "path.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.yaml"));
  std::filesystem::remove_all(dir);
}

// Planning without a task file: a robot, a tool, a scene file in MoveIt's YAML, a start and two
// goal poses make a one-query task; the path starts at the start and the summary names it.
TEST(CliPlan, PlansAQueryWithoutATaskFile) {
  const auto dir = multigoal::tests::scratchDir() / "cli_plan_single";
  const std::string scene = std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/two_boxes.yaml";
  const std::string query = "plan --robot ur5 --tool gripper --scene " + scene +
                            " --start 0.9 -1.6 1.6 -1.57 -1.57 0"
                            " --goal-pose 0.35 -0.35 0.25 0 1 0 0"
                            " --goal-pose 0.3 -0.4 0.3 0 1 0 0 --goals 8 --iterations 2000";
  const Result r = run(query + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = slurp((dir / "summary.json").string());
  EXPECT_NE(summary.find("\"task\": \"two_boxes\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"solved\""), std::string::npos) << summary;
  const auto rows = lines(slurp((dir / "path.csv").string()));
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("0.9,-1.6,1.6,-1.57,-1.57,0", 0), 0u) << rows[1];
  // Bad parts: one line each, usage errors, nothing written.
  const auto bad = dir / "bad";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"plan --task cubicle --scene " + scene,
            "--task and "
            "--robot/--tool/--profile/--scene/--start/--goal-pose/--request/--base/--allow: "
            "give"},
           {"plan --task cubicle --profile vine", "a task, or a scene with a start"},
           {"plan --robot ur5 --tool gripper --start 0 0 0 0 0 0 --goal-pose 0.3 0 0.3 1 0 0 0",
            "--scene: needed without --task"},
           {"plan --robot ur5 --tool gripper --scene " + scene +
                " --start 0 0 0 0 0 0 --goal-pose 0.3 0 0.3 1 0 0",
            "--goal-pose 1: expected 7 numbers (X Y Z QW QX QY QZ), got 6"},
           {"plan --robot ur5 --tool gripper --scene " + scene + " --start 0 0 0 0 0 0",
            "--goal-pose: needed without --task"}}) {
    const Result b = run(args + " --out " + bad.string());
    EXPECT_EQ(b.code, 2) << args;
    EXPECT_NE(b.err.find(message), std::string::npos) << b.err;
    EXPECT_EQ(lines(b.err).size(), 1u) << b.err;
    EXPECT_FALSE(std::filesystem::exists(bad));
  }
  std::filesystem::remove_all(dir);
}

// optimise and check take the same scene, robot and tool without a task file: the optimiser
// reaches a goal of the one query, check names the contact in the scene's world.
TEST(CliPlan, OptimisesAndChecksWithoutATaskFile) {
  const auto dir = multigoal::tests::scratchDir() / "cli_optimise_single";
  const std::string scene = std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/two_boxes.yaml";
  const std::string parts = " --robot ur5 --tool gripper --scene " + scene;
  Result r = run("optimise" + parts +
                 " --start 0.9 -1.6 1.6 -1.57 -1.57 0 --goal-pose 0.35 -0.35 0.25 0 1 0 0"
                 " --goals 4 --out " +
                 dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = slurp((dir / "summary.json").string());
  EXPECT_NE(summary.find("\"task\": \"two_boxes\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"solved\""), std::string::npos) << summary;
  const auto rows = lines(slurp((dir / "path.csv").string()));
  ASSERT_GE(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("0.9,-1.6,1.6,-1.57,-1.57,0", 0), 0u) << rows[1];
  std::filesystem::remove_all(dir);

  r = run("check" + parts + " --config 0.9 -1.6 1.6 -1.57 -1.57 0");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "valid\n");
  r = run("check" + parts + " --config 0 0 3.14159 0 0 0");  // the elbow folded
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.out.rfind("invalid: ", 0), 0u) << r.out;
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"check --robot ur5 --scene " + scene + " --config 0 0 0 0 0 0",
            "--tool: needed without --task"},
           {"check --task cubicle --scene " + scene + " --config 0 0 0 0 0 0",
            "give a task, or a scene, not both"},
           {"check --config 0 0 0 0 0 0", "give a task, or --robot, --tool and --scene"},
           {"optimise --robot ur5 --tool gripper --scene " + scene + " --start 0 0 0 0 0 0 --out " +
                dir.string(),
            "--goal-pose: needed without --task"}}) {
    const Result b = run(args);
    EXPECT_EQ(b.code, 2) << args;
    EXPECT_NE(b.err.find(message), std::string::npos) << b.err;
    EXPECT_EQ(lines(b.err).size(), 1u) << b.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// Issue 17: `view` writes one page from paths and run directories; a path of the wrong joint
// count, a run without a path, an unknown query, labels that do not match and an unwritable
// page are one-line errors with nothing written; a path off the query's start is a warning.
TEST(CliView, WritesAPageAndRefusesBadPathsInOneLine) {
  if (!MULTIGOAL_VIEWER_BUILT) GTEST_SKIP() << "configured with -DMULTIGOAL_VIEWER=OFF";
  const std::string start =
      "0.959131875,-2.219173262,-2.101649917,1.179230525,0.611664452,1.570796327";
  const std::string good =
      writeFile("view_good.csv", "q1,q2,q3,q4,q5,q6\n" + start + "\n0,-1.5,1.5,-1.5,-1.5,0\n");
  const std::string page = good + ".html";
  Result r =
      run("view --task cubicle --query 0 --path " + good + " --label straight --out " + page);
  EXPECT_EQ(r.code, 0) << r.err;
  // Straight through the shelf: drawn as given, its motion said to be unchecked (issue 32).
  EXPECT_EQ(r.err, "multigoal view: warning: " + good +
                       ": in collision (segment 1 is in collision); its motion is not checked\n");
  EXPECT_EQ(r.out.rfind("wrote " + page + " (1 path, ", 0), 0u) << r.out;
  const std::string html = slurp(page);
  EXPECT_NE(html.find("\"label\":\"straight\""), std::string::npos);
  std::filesystem::remove(page);

  const std::string off = writeFile(
      "view_off.csv", "q1,q2,q3,q4,q5,q6\n0,-1.5,1.5,-1.5,-1.5,0\n0,-1.5,1.5,-1.5,-1.5,1\n");
  r = run("view --task cubicle --query 0 --path " + off + " --out " + page);
  EXPECT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(lines(r.err)[0].rfind("multigoal view: warning: " + off + ": does not start", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("does not start at the query's start"), std::string::npos);
  std::filesystem::remove(page);

  const std::string five = writeFile("view_five.csv", "q1,q2,q3,q4,q5\n0,0,0,0,0\n1,1,1,1,1\n");
  r = run("view --task cubicle --path " + five + " --out " + page);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(five), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(page));

  const auto dir = multigoal::tests::scratchDir() / "cli_view_run";
  ASSERT_NE(run("plan --task vine --query 0 --iterations 50 --out " + dir.string()).code, 0);
  r = run("view --task vine --path " + dir.string() + " --out " + page);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "multigoal view: error: " + dir.string() +
                       ": no path.csv (the run's status is no_path)\n");
  std::filesystem::remove_all(dir);

  // plan --view writes the page beside its outputs; a rerun without it (or without a path)
  // leaves no page of another run there.
  ASSERT_EQ(
      run("plan --task cubicle --query 0 --planner RRTConnect --iterations 3000 --view --out " +
          dir.string())
          .code,
      0);
  EXPECT_TRUE(std::filesystem::exists(dir / "view.html"));
  // The run's budget is in its panel.
  EXPECT_NE(slurp((dir / "view.html").string()).find("[\"budget\",\"3000 iterations\"]"),
            std::string::npos);
  ASSERT_EQ(run("plan --task cubicle --query 0 --planner RRTConnect --iterations 3000 --out " +
                dir.string())
                .code,
            0);
  EXPECT_FALSE(std::filesystem::exists(dir / "view.html"));
  std::filesystem::remove_all(dir);

  r = run("view --task cubicle --query 100 --path " + good + " --out " + page);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  r = run("view --task cubicle --path " + good + " --label a --label b --out " + page);
  EXPECT_EQ(r.err, "multigoal view: error: --label: 2 labels for 1 paths\n");
  EXPECT_EQ(r.code, 2);
  const std::string folder = multigoal::tests::scratchDir().string();
  r = run("view --task cubicle --path " + good + " --out " + folder);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(page));
}

// MoveIt's inputs: a MotionPlanRequest beside its scene, the robot placed by its base_link,
// plans to the request's goal (a pose goal given in the world frame ends at the configuration
// it was made from); `import` turns the directory into a task file that `task` reads back.
TEST(CliPlan, PlansAMoveItRequestAndImportsADirectory) {
  const std::string fixtures = std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/motion_bench_maker";
  const std::string base =
      " --base 0 0 0.5 0.7071067811865476 0 0 0.7071067811865476 --base-frame base_link";
  const auto dir = multigoal::tests::scratchDir() / "cli_request";
  const std::string request = "plan --robot ur5 --tool gripper --scene " + fixtures +
                              "/scene0002.yaml --request " + fixtures + "/request0002.yaml" + base +
                              " --goals 8 --iterations 2000";
  Result r = run(request + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp((dir / "summary.json").string()).find("\"budget_source\": \"option\""),
            std::string::npos);
  // Without --time or --iterations, the request's allowed_planning_time (1 s in request0001)
  // is the budget, said on the line (stdout or, without a path, stderr) and in the summary.
  {
    const auto budget_dir = multigoal::tests::scratchDir() / "cli_request_budget";
    const Result b =
        run("plan --robot ur5 --tool gripper --scene " + fixtures + "/scene0001.yaml --request " +
            fixtures + "/request0001.yaml" + base + " --goals 8 --out " + budget_dir.string());
    ASSERT_TRUE(b.code == 0 || b.code == 5) << b.err;
    EXPECT_NE((b.out + b.err).find(" s (the request's allowed_planning_time, 1 s); wrote "),
              std::string::npos)
        << b.out << b.err;
    const std::string summary = slurp((budget_dir / "summary.json").string());
    EXPECT_NE(summary.find("\"budget_source\": \"request\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"seconds\": 1.0"), std::string::npos) << summary;
  }
  const auto rows = lines(slurp((dir / "path.csv").string()));
  ASSERT_GE(rows.size(), 3u);
  std::vector<double> last;
  std::stringstream row(rows.back());
  for (std::string cell; std::getline(row, cell, ',');) last.push_back(std::stod(cell));
  const std::vector<double> goal = {0.3, -1.2, 1.4, -1.8, -1.57, 0.2};
  ASSERT_EQ(last.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(std::remainder(last[j] - goal[j], 2 * M_PI), 0.0, 1e-6) << rows.back();
  }
  // Issue 32: MoveIt's inputs are in MoveIt's frame unless asked otherwise: without
  // --base-frame, --base places base_link (the same run, to the byte), not the DH base.
  const auto moveit_default = multigoal::tests::scratchDir() / "cli_request_default";
  std::string unframed = request;
  unframed.erase(unframed.find(" --base-frame base_link"), 23);
  r = run(unframed + " --out " + moveit_default.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp((moveit_default / "path.csv").string()), slurp((dir / "path.csv").string()));
  std::string as_dh = unframed + " --base-frame dh";
  r = run(as_dh + " --out " + (moveit_default / "dh").string());
  EXPECT_TRUE(r.code != 0 || slurp((moveit_default / "dh" / "path.csv").string()) !=
                                 slurp((dir / "path.csv").string()))
      << "the DH base is another place";

  const std::string task = (dir / "imported.yaml").string();
  r = run("import --dir " + fixtures + " --robot ur5 --tool gripper" + base + " --out " + task);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + task + ": 2 queries, 2 scene(s)\n");
  r = run("task --task " + task);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("every start configuration valid"), std::string::npos) << r.out;

  const auto bad = dir / "bad";
  // A start beyond the cubicle profile's limits is a fault of the request file, named.
  const std::string outside = (dir / "outside.yaml").string();
  {
    std::ifstream in(fixtures + "/request0001.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string changed = text.str();
    changed.replace(changed.find("[0.9, -1.6"), 4, "[7.0");
    std::ofstream(outside) << changed;
  }
  for (const auto& [args, message, code] : std::vector<std::tuple<std::string, std::string, int>>{
           {request + " --start 0 0 0 0 0 0", "--request and --start/--goal-pose", 2},
           {"plan --robot ur5 --tool gripper --scene " + fixtures + "/scene0002.yaml --request " +
                fixtures + "/request0002.yaml --base-frame tool0",
            "--base-frame: 'tool0' is not one of dh, base_link", 2},
           {"plan --robot ur5 --tool gripper --scene " + fixtures + "/scene0002.yaml --request " +
                fixtures + "/scene0002.yaml",
            "scene0002.yaml:", 3},
           {"plan --robot ur5 --tool gripper --scene " + fixtures + "/scene0002.yaml --request " +
                outside + " --goals 8 --iterations 10",
            outside + ": start_state: start configuration is invalid: joint 1 outside limits", 3},
           {"import --dir " + fixtures + "/scene0001.yaml --robot ur5 --tool gripper --out " +
                bad.string(),
            "scene0001.yaml: not a directory", 3}}) {
    const Result b = run(args + (args.rfind("import", 0) == 0 ? "" : " --out " + bad.string()));
    EXPECT_EQ(b.code, code) << args;
    EXPECT_NE(b.err.find(message), std::string::npos) << b.err;
    EXPECT_EQ(lines(b.err).size(), 1u) << b.err;
    EXPECT_FALSE(std::filesystem::exists(bad));
  }
  std::filesystem::remove_all(dir);
}

// plan runs either family by its registry name: the optimiser on the same road, its iteration
// budget its solver iterations summed over its starts, the goal it reaches ranked.
TEST(CliPlan, RunsTheOptimiserAndTheHybridByTheirRegistryNames) {
  // RRTConnect*+S, the hybrid's first phase, needs more iterations than the optimiser's starts.
  for (const auto& [planner, budget] : {std::pair<std::string, long>{"optimiser-discrete", 300},
                                        {"hybrid-discrete-nlopt-auglag", 2000}}) {
    const auto dir = multigoal::tests::scratchDir() / "cli_plan_opt";
    const Result r = run("plan --task cubicle --query 3 --goals 4 --planner " + planner +
                         " --iterations " + std::to_string(budget) + " --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("solved: " + planner + ", 4 goals, path length ", 0), 0u) << r.out;
    const std::string summary = slurp((dir / "summary.json").string());
    EXPECT_NE(summary.find("\"planner\": \"" + planner + "\""), std::string::npos) << summary;
    // Iterations (the optimiser's: solver iterations summed over the starts; the hybrid's:
    // sampling and solver iterations together) within the budget: a start begun under it may
    // end past it by its own limit, 100; fewer when the lower bound skips starts.
    const auto at = summary.find("\"iterations\": ");
    ASSERT_NE(at, std::string::npos) << summary;
    const long iterations = std::stol(summary.substr(at + 14));
    EXPECT_GT(iterations, 0);
    EXPECT_LT(iterations, budget + 100);
    EXPECT_NE(summary.find("\"goal_rank\": "), std::string::npos) << summary;
    const auto rows = lines(slurp((dir / "path.csv").string()));
    ASSERT_GE(rows.size(), 3u);
    std::filesystem::remove_all(dir);
  }
}

TEST(CliPlan, StartInCollisionIsRejected) {
  std::ifstream in(std::string(MULTIGOAL_TEST_DATA_DIR) + "/tasks/cubicle.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from =
      "start: [0.959131875, -2.219173262, -2.101649917, 1.179230525, 0.611664452, 1.570796327]";
  text.replace(text.find(from), from.size(), "start: [3.14159, -0.8, 0.8, -1.5, 0, 0]");
  const std::string path = writeFile("plan_task.yaml", text);
  const auto never = multigoal::tests::scratchDir() / "never";
  const Result r = run("plan --task " + path + " --iterations 10 --out " + never.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("multigoal plan: error: query 0: start configuration is invalid: wrist1 - "
                        "shelf_wall_2",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(never / "summary.json"));
}

TEST(CliOptimise, WritesASummaryWhateverTheOutcome) {
  const auto dir = multigoal::tests::scratchDir() / "cli_optimise";
  const Result r =
      run("optimise --task cubicle --query 5 --goals 1 --backend ceres --out " + dir.string());
  EXPECT_TRUE(r.code == 0 || r.code == 5) << r.err;
  const std::string summary = slurp((dir / "summary.json").string());
  // The registry's one spelling, as in a sweep's runs.csv and the OMPL logs.
  EXPECT_NE(summary.find("\"planner\": \"optimiser-discrete-ceres\""), std::string::npos)
      << summary;
  // No --time: no bound on its starts.
  EXPECT_NE(summary.find("\"budget\": {\n    \"seconds\": null\n  }"), std::string::npos)
      << summary;
  EXPECT_EQ(std::filesystem::exists(dir / "path.csv"), r.code == 0);
  std::filesystem::remove_all(dir);
}

// Issue 32, item 8: `optimise` is the road `plan` takes (the registry's planner, the exact
// referee on the path it reports) and writes plan's summary.json with the optimiser's figures
// beside it: the same path as `plan --planner optimiser-discrete-nlopt-auglag`, to the byte.
TEST(CliOptimise, IsThePlanRoadWithTheOptimisersFigures) {
  const auto a = multigoal::tests::scratchDir() / "cli_optimise_road";
  const auto b = multigoal::tests::scratchDir() / "cli_plan_road";
  const Result o =
      run("optimise --task cubicle --query 12 --goals 3 --backend nlopt-auglag "
          "--time 100 --out " +
          a.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const Result p =
      run("plan --task cubicle --query 12 --goals 3 --planner "
          "optimiser-discrete-nlopt-auglag --time 100 --out " +
          b.string());
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(slurp((a / "path.csv").string()), slurp((b / "path.csv").string()));
  const std::string summary = slurp((a / "summary.json").string());
  for (const char* key :
       {"\"reason\": ", "\"query_id\": \"", "\"time_to_first_solution\": ", "\"task_digest\": \"",
        "\"goal_rank\": ", "\"feasible_starts\": ", "\"stop_reason\": "}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << summary;
  }
  const std::string planned = slurp((b / "summary.json").string());
  const auto length = [](const std::string& text) {
    const auto at = text.find("\"path_length\": ");
    return text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(length(summary), length(planned));
}

// Issue 32, item 7: a robot standing on a table touches it whatever the arm does: said once,
// naming the contact and how to allow it, not a per-configuration verdict of rounding.
TEST(CliCheck, ABaseOnATableIsNamedOnceOrAllowed) {
  const std::string scene = writeFile(
      "table.yaml",
      "name: table\nobjects:\n  - {id: table, shape: box, size: [1, 1, 0.02], position: [0.3, "
      "0, -0.01]}\n");
  const std::string check =
      "check --robot ur5 --tool gripper --scene " + scene + " --config 0.3 -1.2 1.4 -0.5 1.1 0.2";
  Result r = run(check);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err,
            "multigoal check: error: table: query '0': the robot's base touches the scene "
            "whatever the arm does (base - table): allow it (a task's allowed_contacts: [base, "
            "table], or --allow base:table) or move the object\n");
  r = run(check + " --allow base:table");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "valid\n");
  r = run(check + " --allow base");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "multigoal check: error: --allow: 'base' is not BODY:OBJECT\n");
  r = run(check + " --allow base:chair");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "multigoal check: error: --allow: 'base:chair': the scene has no object 'chair'\n");
}

TEST(CliBadRobotFile, NamesTheFileAndLine) {
  const auto path = multigoal::tests::scratchDir() / "cli_robot.yaml";
  std::ofstream(path) << "name: broken\ndh:\n  d1: 0.1\n  a2: x\n";
  const Result r = run("ik --robot " + path.string() + " --pose 0.4 0.3 0.45 0 1 0 0");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err,
            "multigoal ik: error: " + path.string() + ":4: dh.a2: expected a number, got 'x'\n");
}

}  // namespace

namespace {

// Issue 33: `plan` with a sweep row's task, query, planner, selection, N and seed, at the sweep's
// iteration budget, gives that run's path to the bit, for every family: the sweep and `plan`
// prepare the query by one builder (the collision-free pool, the run's seed mixed from seed and
// query) and run it by one plan(). The sweep looks at its checkpoints in between; the sampling
// planners' sliced solves continue one run.
TEST(CliPlan, ReproducesASweepRowOfEachFamily) {
  const auto dir = multigoal::tests::scratchDir() / "cli_plan_reproduces_sweep";
  std::filesystem::remove_all(dir);
  const Result sweep =
      run("compare --task cubicle --query-list 3 --planners 'RRTConnect*+S,optimiser-discrete,"
          "hybrid-discrete' --goals 8 --select random --seeds 2 --iterations 1200 --jobs 1 "
          "--no-report --out " +
          (dir / "sweep").string());
  ASSERT_EQ(sweep.code, 0) << sweep.err;
  for (const auto& [planner, stem] : std::vector<std::pair<std::string, std::string>>{
           {"RRTConnect*+S", "RRTConnect_star_plusS"},
           {"optimiser-discrete", "optimiser-discrete"},
           {"hybrid-discrete", "hybrid-discrete"}}) {
    const auto out = dir / stem;
    const Result r =
        run("plan --task cubicle --query 3 --planner '" + planner +
            "' --goals 8 --select random --seed 2 --iterations 1200 --out " + out.string());
    ASSERT_EQ(r.code, 0) << planner << ": " << r.err;
    const std::string row_path =
        (dir / "sweep" / "paths" / ("cubicle.3." + stem + ".random.8.2.csv")).string();
    ASSERT_TRUE(std::filesystem::exists(row_path)) << row_path;
    const std::string planned = slurp((out / "path.csv").string());
    EXPECT_FALSE(planned.empty()) << planner;
    EXPECT_EQ(planned, slurp(row_path)) << planner;
  }
}

}  // namespace

namespace {

// Issue 35: a goal set every configuration of which is in contact says so, with the contacts of
// the closest goals as `check` words them, instead of a planner's "Invalid goal"; nothing is
// written.
TEST(CliPlan, AGoalSetAllInContactSaysWhatTouches) {
  const std::string scene =
      writeFile("blocked.yaml",
                "name: blocked\nobjects:\n  - {id: blocker, shape: box, size: [0.12, 0.12, 0.12], "
                "position: [0.35, -0.35, 0.25], orientation: [1, 0, 0, 0]}\n");
  const auto out = multigoal::tests::scratchDir() / "cli_plan_blocked";
  const Result r = run("plan --robot ur5 --tool gripper --scene " + scene +
                       " --start 0.9 -1.6 1.6 -1.57 -1.57 0 --goal-pose 0.35 -0.35 0.25 0 1 0 0"
                       " --iterations 100 --out " +
                       out.string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("multigoal plan: error: query 0: every one of the 512 goal "
                        "configurations is in contact (the closest: gripper_finger_left - blocker",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}

}  // namespace
