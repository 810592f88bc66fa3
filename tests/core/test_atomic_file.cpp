#include "multigoal/core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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
  const fs::path dir = fs::temp_directory_path() / "multigoal_atomic_test";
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

}  // namespace
}  // namespace multigoal
