#include "multigoal/core/data_paths.h"

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "multigoal/core/errors.h"

// Defined (weak) by the source file that an installed package's CMake configuration adds to every
// program linking multigoal: that package's data directory. Absent elsewhere.
// Hidden: each program or module resolves it when it is linked, never from another one loaded
// beside it.
extern "C" __attribute__((weak, visibility("hidden"))) const char* multigoal_installed_data_dir();

namespace multigoal {
namespace fs = std::filesystem;

namespace {

bool holdsData(const fs::path& dir) {
  std::error_code ignored;
  return !dir.empty() && fs::is_directory(dir / "robots", ignored);
}

// The prefix that SUBDIR (relative, whole components) ends DIR in: "/opt/mg" for
// "/opt/mg/lib/python3.11/dist-packages" and "lib/python3.11/dist-packages"; else empty.
fs::path prefixBefore(fs::path dir, const fs::path& subdir) {
  if (subdir.empty() || subdir.is_absolute()) return {};
  std::vector<fs::path> parts;  // "lib/python3.11/dist-packages/" has an empty last one
  for (const fs::path& part : subdir) {
    if (!part.empty() && part != ".") parts.push_back(part);
  }
  for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
    if (dir.filename() != *part) return {};
    dir = dir.parent_path();
  }
  return dir;
}

// The directory of the file this code runs from (empty when unknown): the shared object that holds
// it (the Python module), else the executable (/proc/self/exe: dladdr names the main program by its
// argv[0]). Not both: the interpreter that loaded a module says nothing about the module's prefix.
fs::path findImageDirectory() {
  std::error_code ec;
  static const char anchor = 0;
  Dl_info info{};
  link_map* image = nullptr;
  if (dladdr1(&anchor, &info, reinterpret_cast<void**>(&image), RTLD_DL_LINKMAP) != 0 &&
      image != nullptr && image->l_name != nullptr && *image->l_name != '\0') {
    const fs::path file = fs::weakly_canonical(image->l_name, ec);  // absolute when it exists
    return !ec && fs::is_regular_file(file, ec) ? file.parent_path() : fs::path();
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// Found once, when first asked; and asked when the library is loaded, before a program can change
// its working directory (a module loaded by a relative path is named relative to it).
const fs::path& imageDirectory() {
  static const fs::path dir = findImageDirectory();
  return dir;
}
[[maybe_unused]] const bool kImageDirectoryFound = !imageDirectory().empty();

bool inside(const fs::path& dir, const char* root_name) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(root_name, ec);
  if (ec || root.empty()) return false;
  const auto mismatch = std::mismatch(root.begin(), root.end(), dir.begin(), dir.end());
  return mismatch.first == root.end();
}

}  // namespace

bool runsFromBuildTree() { return inside(imageDirectory(), MULTIGOAL_BUILD_DIR); }

std::vector<std::string> dataDirectoryCandidates() {
  std::vector<std::string> own;
  // A program built against an installed package: the prefix its CMake package was found in.
  if (multigoal_installed_data_dir != nullptr) {
    const char* dir = multigoal_installed_data_dir();
    if (dir != nullptr && *dir != '\0') own.emplace_back(dir);
  }
  // An installed program or module: its own prefix, wherever the prefix was moved.
  for (const char* subdir : {MULTIGOAL_INSTALL_BIN_SUBDIR, MULTIGOAL_INSTALL_PYTHON_SUBDIR,
                             MULTIGOAL_PIP_PYTHON_SUBDIR}) {
    const fs::path prefix = prefixBefore(imageDirectory(), subdir);
    if (!prefix.empty()) own.push_back((prefix / MULTIGOAL_INSTALL_DATA_SUBDIR).string());
  }
  // Nothing leads an installed copy back to the build machine's trees.
  if (!own.empty()) return own;
  if (runsFromBuildTree()) return {MULTIGOAL_SOURCE_DATA_DIR};
  return {MULTIGOAL_INSTALL_DATA_DIR};  // a program of unknown place: the prefix configured
}

std::optional<std::string> installedDataDirectory(std::string* looked) {
  for (const std::string& candidate : dataDirectoryCandidates()) {
    if (holdsData(candidate)) return candidate;
    if (looked != nullptr) {
      std::error_code ec;
      const char* why = fs::is_directory(candidate, ec) ? " (no robots/ in it)"
                        : fs::exists(candidate, ec)     ? " (not a directory)"
                                                        : " (missing)";
      *looked += (looked->empty() ? "" : ", ") + candidate + why;
    }
  }
  return std::nullopt;
}

std::string dataDirectory() {
  if (const char* env = std::getenv("MULTIGOAL_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code ec;
    if (!fs::is_directory(env, ec)) {
      throw DataError(
          std::string("MULTIGOAL_DATA_DIR=") + env + " is not a directory" +
          (ec && ec != std::errc::no_such_file_or_directory ? " (" + ec.message() + ")" : ""));
    }
    return env;
  }
  std::string looked;
  if (auto dir = installedDataDirectory(&looked)) return *dir;
  throw DataError("no multigoal data directory: looked in " + looked + "; set MULTIGOAL_DATA_DIR");
}

std::vector<std::string> listDataNames(const std::string& subdir) {
  std::vector<std::string> names;
  const fs::path dir = fs::path(dataDirectory()) / subdir;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void requireRegularFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw DataError(path + ": is a directory, not a file");
  }
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw DataError(path + ": is not a regular file");
  }
}

std::string resolveDataFile(const std::string& subdir, const std::string& name) {
  const bool is_path = name.find('/') != std::string::npos ||
                       (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
  if (is_path) {
    if (!fs::is_regular_file(name)) {
      throw DataError(name + (fs::is_directory(name) ? ": is a directory, not a file"
                              : fs::exists(name)     ? ": not a regular file"
                                                     : ": no such file"));
    }
    return name;
  }
  const fs::path file = fs::path(dataDirectory()) / subdir / (name + ".yaml");
  if (fs::is_regular_file(file)) return file.string();
  std::string known;
  for (const auto& n : listDataNames(subdir)) known += (known.empty() ? "" : ", ") + n;
  std::string noun = subdir;
  if (!noun.empty() && noun.back() == 's') noun.pop_back();
  if (known.empty()) known = "none in " + (fs::path(dataDirectory()) / subdir).string();
  throw DataError("unknown " + noun + " '" + name + "' (known: " + known + ")");
}

}  // namespace multigoal
