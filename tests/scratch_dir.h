#pragma once
/// \file
/// \brief The one folder a test process writes its files in: `multigoal_test_PID_XXXXXX` in
/// the system's temporary folder (TMPDIR), made by mkdtemp on first use (a new name, only this
/// user's, whatever else the temporary folder holds) and removed with all it holds when the
/// process ends normally, so that a passing run leaves nothing behind. ctest runs each test in
/// a process of its own, so tests running in parallel never share it. A test that crashes or
/// is killed leaves it, for a look at what the test had written.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace multigoal::tests {

inline const std::filesystem::path& scratchDir() {
  struct Folder {
    pid_t owner = ::getpid();
    std::filesystem::path path;
    Folder() {
      const std::string name = (std::filesystem::temp_directory_path() /
                                ("multigoal_test_" + std::to_string(owner) + "_XXXXXX"))
                                   .string();
      std::vector<char> buffer(name.begin(), name.end());
      buffer.push_back('\0');
      if (::mkdtemp(buffer.data()) == nullptr) {
        throw std::system_error(errno, std::generic_category(), "mkdtemp " + name);
      }
      path = buffer.data();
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
