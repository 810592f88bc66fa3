#include "multigoal/core/directory_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <unistd.h>
#include <csignal>

#include <filesystem>
#include <optional>

#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace multigoal {
namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = multigoal::tests::scratchDir() / ("lock_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(DirectoryLock, OneHolderAtATimeAndTheRefusalNamesIt) {
  const fs::path d = freshDir("one");
  std::optional<DirectoryLock> first;
  first.emplace(d.string());
  // A second lock (here in the same process, as in another) is refused without waiting.
  try {
    DirectoryLock second(d.string());
    FAIL() << "a second lock was granted";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()),
              d.string() + ": another multigoal process (pid " + std::to_string(::getpid()) +
                  ") is writing this directory; wait for it or use another directory");
  }
  first.reset();
  EXPECT_NO_THROW(DirectoryLock again(d.string()));
}

TEST(DirectoryLock, AKilledHolderLeavesNoStaleLock) {
  const fs::path d = freshDir("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    DirectoryLock held(d.string());
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
    ::pause();  // until killed
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);  // the child holds the lock
  EXPECT_THROW(DirectoryLock(d.string()), DataError);
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_NO_THROW(DirectoryLock after(d.string()));
  EXPECT_TRUE(fs::exists(d / ".multigoal.lock"));
}

TEST(DirectoryLock, RefusesALinkAndAMissingDirectory) {
  const fs::path d = freshDir("link");
  fs::create_symlink(d / "elsewhere", d / ".multigoal.lock");
  EXPECT_THROW(DirectoryLock(d.string()), DataError);
  EXPECT_FALSE(fs::exists(d / "elsewhere"));  // nothing created through the link
  EXPECT_THROW(DirectoryLock((d / "missing").string()), DataError);
}

}  // namespace
}  // namespace multigoal
