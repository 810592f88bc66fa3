// The page's data: what the viewer draws is what the library computes (frames by forward
// kinematics, the goal set ranked, the reached goal found), bad paths are refused, and data
// cannot end the page's script early. The page in a browser: test_view_page.sh.
#include "multigoal/view/view_page.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/trajectory/time_optimal.h"
#include "scratch_dir.h"

namespace multigoal::view {
namespace {

using nlohmann::json;

struct Fixture {
  tasks::Task task = tasks::task("cubicle");
  tasks::TaskContext context = tasks::loadContext(task);
  // From query 0's start straight to its closest goal (through the shelf: the page draws what
  // it is given, and warns that its motion is not checked).
  goalsets::GoalSet goals = goalsets::select(
      tasks::goalSet(task, context, 0), goalsets::Selection::kClosest, 1, 0, task.queries[0].start);
  ViewPath path() const {
    return {"straight", {task.queries[0].start, goals[0].q}, {{"planner", "none"}}, ""};
  }
};

TEST(ViewData, FramesGoalsAndFiguresAreTheLibrarysOwn) {
  const Fixture f;
  std::vector<std::string> warnings;
  const json data = json::parse(viewData(f.task, f.context, 0, {f.path()}, {}, &warnings));
  EXPECT_EQ(warnings, std::vector<std::string>{"straight: in collision (segment 1 is in "
                                               "collision); its motion is not checked"});
  EXPECT_EQ(data["objects"].size(), f.task.scenes[0].objects.size());
  EXPECT_EQ(data["bodies"].size(), f.context.geometry.bodies.size());
  ASSERT_EQ(data["goals"].size(), 256u);
  EXPECT_EQ(data["goals"][0]["rank"], 1);

  const json& p = data["paths"][0];
  EXPECT_EQ(p["reached_goal"], 0);  // the goals are listed by rank: the closest first
  const trajectory::TimeOptimalTrajectory traj({f.task.queries[0].start, f.goals[0].q},
                                               f.context.model.max_velocity,
                                               f.context.model.max_acceleration);
  const std::size_t frames = p["times"].size();
  EXPECT_EQ(frames, traj.sampleAtRate(30.0).size());
  EXPECT_NEAR(p["times"][frames - 1].get<double>(), traj.duration(), 1e-4);
  // The last frame is the goal: its joints, and its flange frame (link 6) by forward kinematics,
  // to the 0.1 mm the page is written with.
  const kinematics::LinkFrames fk = kinematics::forwardKinematics(f.context.model, f.goals[0].q);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(p["q"][frames - 1][j].get<double>(), f.goals[0].q[static_cast<int>(j)], 1e-5);
  }
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_NEAR(p["frames"][frames - 1][5 * 12 + 9 + r].get<double>(),
                fk[6].translation()[static_cast<int>(r)], 6e-5);
  }
  const Eigen::Vector3d tcp = (fk[6] * f.context.tool.X_FT).translation();
  EXPECT_NEAR(p["tcp"][frames - 1][2].get<double>(), tcp.z(), 6e-5);
  // The run's own figures first, then the page's.
  EXPECT_EQ(p["figures"][0][0], "planner");
  EXPECT_EQ(p["figures"][2][0], "execution time");
  EXPECT_NE(p["figures"][2][1].get<std::string>().find("(time-optimal, in collision)"),
            std::string::npos);
  EXPECT_EQ(p["figures"].back()[1], "rank 1 of 256 (IK branch " +
                                        std::to_string(f.goals[0].ik_index) + ", equivalent " +
                                        std::to_string(f.goals[0].equivalent_index) + ")");
}

TEST(ViewData, LongTrajectoriesAndLargeGoalSetsAreBounded) {
  const Fixture f;
  ViewOptions options;
  options.max_frames = 20;
  const json data = json::parse(viewData(f.task, f.context, 0, {f.path()}, options));
  EXPECT_LE(data["paths"][0]["times"].size(), 21u);  // sampleAtRate adds the last instant
  // A goal set larger than kMaxGoals (the pose three times: 768 goals) lists the closest.
  Fixture many;
  auto& poses = many.task.queries[0].goal_poses;
  poses = {poses[0], poses[0], poses[0]};
  const json big = json::parse(viewData(many.task, many.context, 0, {many.path()}));
  EXPECT_EQ(big["goals"].size(), kMaxGoals);
  EXPECT_EQ(big["paths"][0]["reached_goal"], 0);
}

TEST(ViewData, BadPathsAreRefusedAndAWrongStartIsAWarning) {
  const Fixture f;
  ViewPath short_joints = f.path();
  short_joints.waypoints[1] = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(viewData(f.task, f.context, 0, {short_joints}), InvalidArgument);
  ViewPath nan = f.path();
  nan.waypoints[1][2] = std::nan("");
  EXPECT_THROW(viewData(f.task, f.context, 0, {nan}), InvalidArgument);
  ViewPath still = f.path();
  still.waypoints = {f.task.queries[0].start, f.task.queries[0].start};
  EXPECT_THROW(viewData(f.task, f.context, 0, {still}), InvalidArgument);
  EXPECT_THROW(viewData(f.task, f.context, 100, {f.path()}), InvalidArgument);
  EXPECT_THROW(viewData(f.task, f.context, 0, {}), InvalidArgument);
  EXPECT_THROW(viewData(f.task, f.context, 0, std::vector<ViewPath>(kMaxPaths + 1, f.path())),
               InvalidArgument);
  ViewPath far = f.path();
  far.waypoints[1][0] = 101.0;
  EXPECT_THROW(viewData(f.task, f.context, 0, {far}), InvalidArgument);
  // From a file: a DataError naming it, with its control characters shown as '?'.
  far.source = "runs/a\nb.csv";
  try {
    viewData(f.task, f.context, 0, {far});
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), "runs/a?b.csv: a joint value beyond 100 rad");
  }

  ViewPath elsewhere = f.path();
  elsewhere.waypoints[0][0] += 0.5;
  std::vector<std::string> warnings;
  const json data = json::parse(viewData(f.task, f.context, 0, {elsewhere}, {}, &warnings));
  ASSERT_EQ(warnings.size(), 2u);  // and its motion is not checked: it is in collision
  EXPECT_EQ(warnings[0], "straight: does not start at the query's start (0.500 rad away)");
  EXPECT_EQ(data["warnings"][0], warnings[0]);
}

TEST(ViewPage, DataCannotEndThePagesScript) {
  const Fixture f;
  ViewPath path = f.path();
  path.label = "</script><script>alert(1)</script>";
  const std::string page = (multigoal::tests::scratchDir() / "view.html").string();
  writeViewPage(page, viewData(f.task, f.context, 0, {path}));
  std::ifstream in(page);
  std::stringstream text;
  text << in.rdbuf();
  const std::string html = text.str();
  std::size_t closings = 0;
  for (std::size_t at = html.find("</script"); at != std::string::npos;
       at = html.find("</script", at + 1)) {
    ++closings;
  }
  EXPECT_EQ(closings, 2u) << "the data's and the viewer's own";
  EXPECT_NE(html.find("\\u003c/script>\\u003cscript>alert(1)"), std::string::npos);
  std::filesystem::remove(page);
  // A directory is not replaced, and nothing is left beside it.
  const std::string dir = multigoal::tests::scratchDir().string();
  EXPECT_THROW(writeViewPage(dir, "{}"), DataError);
}

}  // namespace
}  // namespace multigoal::view
