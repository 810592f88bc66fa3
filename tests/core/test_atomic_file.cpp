#include "multigoal/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace multigoal {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, CommitReplacesTargetAbandonLeavesItAlone) {
  const fs::path dir = multigoal::tests::scratchDir() / "atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "out.csv";
  std::ofstream(target) << "old\n";
  {
    AtomicFile f(target.string());
    f.stream() << "half";
  }  // destroyed without commit
  EXPECT_EQ(slurp(target), "old\n");
  {
    AtomicFile f(target.string());
    f.stream() << "new\n";
    f.commit();
  }
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

std::string refusal(const std::string& target) {
  try {
    AtomicFile f(target);
    f.stream() << "x";
    f.commit();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

// Only a regular file or a missing path is replaced: a device node, a directory or a pipe at
// the target is refused with what it is, and so is every failure to write, with the reason.
TEST(AtomicFile, RefusesWhatIsNotARegularFileAndSaysWhyWritesFail) {
  const fs::path dir = multigoal::tests::scratchDir() / "atomic_refuse";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path full = dir / "full";
  ASSERT_EQ(::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);  // /dev/full's numbers
  EXPECT_EQ(refusal(full.string()),
            full.string() + ": a character device, not a regular file: not replaced");
  struct stat st {};
  ASSERT_EQ(::stat(full.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node is still there";
  EXPECT_EQ(refusal(dir.string()),
            dir.string() + ": a directory, not a regular file: not replaced");
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
  EXPECT_EQ(refusal(fifo.string()), fifo.string() + ": a pipe, not a regular file: not replaced");
  EXPECT_EQ(refusal(""), "output file: the path is empty");
  const fs::path missing = dir / "no" / "such" / "out.csv";
  EXPECT_EQ(refusal(missing.string()),
            missing.string() + ": cannot be written (No such file or directory)");
  // A link is never followed (issue 32: a link planted in an output directory sent the write
  // elsewhere): refused, the file it names and the link as they were.
  const fs::path file = dir / "real.csv", link = dir / "link.csv";
  std::ofstream(file) << "old\n";
  fs::create_symlink(file, link);
  EXPECT_EQ(refusal(link.string()),
            link.string() +
                ": a symbolic link, not followed: not replaced (write to the file it "
                "names, or remove the link)");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(file), "old\n");
  // A link to a device, or dangling, is refused the same way (generate-task --out /dev/full
  // through a link).
  const fs::path to_full = dir / "to_full", dangling = dir / "dangling";
  fs::create_symlink("/dev/full", to_full);
  fs::create_symlink(dir / "nowhere", dangling);
  EXPECT_NE(refusal(to_full.string()).find(": a symbolic link, not followed"), std::string::npos);
  EXPECT_NE(refusal(dangling.string()).find(": a symbolic link, not followed"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
}

// A write that fails part way (a full disk: ENOSPC; here a file-size limit, EFBIG, which the
// test can set without a small file system) is the system's reason in one line; the target
// keeps what it had and no temporary file is left beside it.
TEST(AtomicFile, AWriteThatFailsPartWayLeavesTheTargetAsItWas) {
  const fs::path dir = multigoal::tests::scratchDir() / "atomic_full";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "runs.csv";
  std::ofstream(target) << "before\n";
  struct rlimit before {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  struct rlimit small = before;
  small.rlim_cur = 4096;
  std::string message;
  {
    // The limit and the ignored signal (else the write kills the process) last for this scope.
    struct Limited {
      struct rlimit before;
      void (*previous)(int);
      ~Limited() {
        ::setrlimit(RLIMIT_FSIZE, &before);
        std::signal(SIGXFSZ, previous);
      }
    } limited{before, std::signal(SIGXFSZ, SIG_IGN)};
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    try {
      AtomicFile out(target.string());
      out.stream() << std::string(1 << 20, 'x');
      out.commit();
    } catch (const DataError& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, target.string() + ": write failed (" + std::strerror(EFBIG) + ")");
  EXPECT_EQ(slurp(target), "before\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

}  // namespace
}  // namespace multigoal
