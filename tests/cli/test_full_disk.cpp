// Issue 32, item 2: every writer of the `multigoal` command on a full disk. A test of its own
// file system (a 16 MB tmpfs it mounts; the tests run as root in CI, and it is skipped where
// mounting is not allowed) is filled, and each writer is run again over a good earlier output:
// it exits 3 with one error line naming the file and the system's reason, the earlier output
// stays as it was, and no temporary is left.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the command with its output and errors kept outside the full file system.
Result run(const std::string& args) {
  static int counter = 0;
  const fs::path out =
      multigoal::tests::scratchDir() / ("full_" + std::to_string(counter) + ".out");
  const fs::path err =
      multigoal::tests::scratchDir() / ("full_" + std::to_string(counter++) + ".err");
  const std::string command =
      std::string(MULTIGOAL_EXE) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// A tmpfs of this test's own, unmounted at the end; fill() leaves `kb` KiB free.
class SmallDisk {
 public:
  explicit SmallDisk(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir_);
    const std::string mount =
        "mount -t tmpfs -o size=16m tmpfs '" + dir_.string() + "' 2>/dev/null";
    mounted_ = ::geteuid() == 0 && std::system(mount.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) (void)!std::system(("umount -l '" + dir_.string() + "'").c_str());
  }
  bool mounted() const { return mounted_; }
  const fs::path& dir() const { return dir_; }
  void fill(std::size_t kb) {
    fs::remove(dir_ / "filler");
    struct statvfs st {};
    ASSERT_EQ(::statvfs(dir_.c_str(), &st), 0);
    const std::size_t free = static_cast<std::size_t>(st.f_bavail) * st.f_frsize;
    const std::size_t size = free > kb * 1024 ? free - kb * 1024 : 0;
    const int fd = ::open((dir_ / "filler").c_str(), O_WRONLY | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::posix_fallocate(fd, 0, static_cast<off_t>(size)), 0);
    ::close(fd);
  }
  void empty() { fs::remove(dir_ / "filler"); }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// Every regular file under `dir` with its bytes (the filler and the directory locks, which
// hold the pid of their last writer, left out).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != "filler" && name != ".multigoal.lock") {
      files[e.path().string()] = slurp(e.path());
    }
  }
  return files;
}

// The files added, removed or changed from `a` to `b`, by name.
std::string changes(const std::map<std::string, std::string>& a,
                    const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, bytes] : a) {
    const auto it = b.find(name);
    if (it == b.end())
      out += " removed " + name;
    else if (it->second != bytes)
      out += " changed " + name;
  }
  for (const auto& [name, bytes] : b) {
    if (!a.count(name)) out += " added " + name;
  }
  return out;
}

// The one error line of a failed writer: exit 3, one line saying "error:", naming a file on the
// full disk and why.
void expectFullDiskError(const Result& r, const std::string& command, const fs::path& disk,
                         const std::string& why) {
  EXPECT_EQ(r.code, 3) << command << "\n" << r.err;
  std::istringstream lines(r.err);
  int errors = 0;
  for (std::string line; std::getline(lines, line);) {
    // Progress lines (compare's) end in a carriage return; the error is a line of its own.
    const auto at = line.find("multigoal " + command + ": error: ");
    if (at == std::string::npos) continue;
    ++errors;
    EXPECT_NE(line.find(disk.string() + "/", at), std::string::npos) << line;
    EXPECT_NE(line.find(why), std::string::npos) << line;
  }
  EXPECT_EQ(errors, 1) << r.err;
}

// Every writer of the command, each with its output on the small disk; `again` changes each
// one's input (a seed, a count, a rate, a tool) so that it has new content to write.
std::vector<std::pair<std::string, std::string>> writerCommands(const fs::path& d, bool again) {
  const std::string fixtures = std::string(MULTIGOAL_TEST_FIXTURES_DIR) + "/motion_bench_maker";
  const std::string path = (d / "plan" / "path.csv").string();
  return {
      {"plan", "plan --task cubicle --query 3 --goals 8 --select random --iterations 1500 --seed " +
                   std::string(again ? "3" : "2") + " --out " + (d / "plan").string()},
      {"optimise", "optimise --task cubicle --query 12 --goals " + std::string(again ? "4" : "3") +
                       " --backend nlopt-auglag --time 100 --out " + (d / "optimise").string()},
      {"time", "time --task cubicle --query 3 --path " + path + " --rate " + (again ? "60" : "50") +
                   " --out " + (d / "trajectory.csv").string()},
      {"generate-task", "generate-task --kind cubicle --seed " + std::string(again ? "2" : "1") +
                            " --out " + (d / "task.yaml").string()},
      {"import", "import --dir " + fixtures + " --robot ur5 --tool " +
                     (again ? "cutter" : "gripper") +
                     " --base 0 0 0.5 0.7071067811865476 0 0 0.7071067811865476 --out " +
                     (d / "imported.yaml").string()},
      {"view", "view --task cubicle --query 3 --path " + path + " --label " +
                   (again ? "again" : "first") + " --out " + (d / "view.html").string()},
      {"compare",
       "compare --task cubicle --planners 'RRTConnect*+S' --goals 1 --select closest "
       "--iterations 300 --query-list " +
           std::string(again ? "3,12" : "3") + " --out " + (d / "sweep").string()},
      {"merge", "merge " + (d / "sweep").string() + " --out " + (d / "merged").string()},
      {"report", "report " + (d / "sweep").string()},
  };
}

TEST(CliFullDisk, EveryWriterFailsInOneLineAndKeepsWhatWasThere) {
  SmallDisk disk(multigoal::tests::scratchDir() / "small_disk");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const fs::path d = disk.dir();
  // Good outputs first, with room to spare.
  for (const auto& [name, command] : writerCommands(d, false)) {
    const Result r = run(command);
    ASSERT_EQ(r.code, 0) << command << "\n" << r.err;
  }
  const auto before = snapshot(d);
  ASSERT_GT(before.count((d / "sweep" / "plots" / "cubicle_families.png").string()), 0u);

  // The same writers on a full disk (a second seed, another query: new content to write).
  disk.fill(0);
  for (const auto& [name, command] : writerCommands(d, true)) {
    expectFullDiskError(run(command), name, d, "No space left on device");
    EXPECT_EQ(changes(before, snapshot(d)), "") << name;
  }

  // With 40 KiB free the report's text files fit and its plots do not: gnuplot, which exits 0
  // with a truncated file, is caught by the plot's own check.
  disk.fill(40);
  const Result report = run("report " + (d / "sweep").string());
  expectFullDiskError(report, "report", d, "(is the disk full?); the previous file is kept");
  for (const auto& [file, bytes] : before) {
    if (file.find("/plots/") != std::string::npos && file.size() > 4 &&
        file.compare(file.size() - 4, 4, ".png") == 0) {
      EXPECT_TRUE(slurp(file) == bytes) << file;
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
  disk.empty();
}

}  // namespace
