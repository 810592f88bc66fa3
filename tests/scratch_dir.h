#pragma once
/// \file
/// \brief The one folder a test process writes its files in: `multigoal_test_PID` in the
/// system's temporary folder (TMPDIR), made on first use and removed with all it holds when
/// the process ends normally, so that a test run leaves nothing behind. ctest runs each test in
/// a process of its own, so tests running in parallel never share it. A test that crashes
/// leaves it, for a look at what the test had written.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace multigoal::tests {

inline const std::filesystem::path& scratchDir() {
  struct Folder {
    pid_t owner = ::getpid();
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("multigoal_test_" + std::to_string(owner));
    Folder() {
      std::filesystem::remove_all(path);  // a crashed process's, whose pid this one reuses
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      // A forked child that exits normally must not take its parent's folder with it.
      if (::getpid() != owner) return;
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

}  // namespace multigoal::tests
