#include "multigoal/tasks/task_digest.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scratch_dir.h"

namespace multigoal::tasks {
namespace {

std::string digestOf(const Task& t) { return taskDigest(t, loadContext(t)); }

// A task's identity is its content as the planner sees it: the same file under another path or
// name is the same task; anything the planner reads, changed by as little as one bit of a
// number, is another.
TEST(TaskDigest, SameContentSameDigestAnyChangeAnother) {
  const Task cubicle = task("cubicle");
  const std::string d = digestOf(cubicle);
  EXPECT_EQ(d.size(), 16u);
  EXPECT_EQ(d.find_first_not_of("0123456789abcdef"), std::string::npos) << d;
  EXPECT_NE(d, digestOf(task("vine")));

  // A copy elsewhere, under another name and generator line: the same task.
  const auto copy = (multigoal::tests::scratchDir() / "copy_of_cubicle.yaml").string();
  Task renamed = cubicle;
  renamed.name = "my-shelf";
  renamed.generator = "edited by hand";
  writeTask(renamed, copy);
  EXPECT_EQ(digestOf(loadTask(copy)), d);

  // The generator's second seed, also named "cubicle": another task.
  EXPECT_NE(digestOf(generateCubicleTask(2)), d);

  Task moved = cubicle;
  moved.queries[3].start[2] = std::nextafter(moved.queries[3].start[2], 10.0);
  EXPECT_NE(digestOf(moved), d) << "a start moved by one ulp";
  Task shifted = cubicle;
  shifted.scenes[0].objects[5].X_WS.translation().x() += 1e-12;
  EXPECT_NE(digestOf(shifted), d) << "an object moved by a picometre";
  Task swapped = cubicle;
  std::swap(swapped.queries[0], swapped.queries[1]);
  EXPECT_NE(digestOf(swapped), d) << "two queries swapped";
  Task allowed = cubicle;
  allowed.queries[0].allowed_contacts.emplace_back("gripper_palm", "shelf_back");
  EXPECT_NE(digestOf(allowed), d) << "an allowed contact";

  // The parts behind the names count, not the names: another tool, another profile.
  Task tool = cubicle;
  tool.tool = "cutter";
  EXPECT_NE(digestOf(tool), d);
  Task profile = cubicle;
  profile.profile = "full";
  EXPECT_NE(digestOf(profile), d);
}

// Strings cannot run into each other in the canonical text: an id "ab" + "c" is not "a" + "bc".
TEST(TaskDigest, StringsAreDelimitedByTheirLength) {
  Task a = task("cubicle");
  Task b = a;
  a.scenes[0].objects[0].id = "ab";
  a.scenes[0].objects[1].id = "c";
  b.scenes[0].objects[0].id = "a";
  b.scenes[0].objects[1].id = "bc";
  EXPECT_NE(taskCanonicalText(a, loadContext(a)), taskCanonicalText(b, loadContext(b)));
}

}  // namespace
}  // namespace multigoal::tasks
