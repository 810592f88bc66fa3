#include "multigoal/core/data_paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "multigoal/core/errors.h"

namespace multigoal {
namespace fs = std::filesystem;

std::string dataDirectory() {
  if (const char* env = std::getenv("MULTIGOAL_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!fs::is_directory(env)) {
      throw DataError(std::string("MULTIGOAL_DATA_DIR=") + env + " is not a directory");
    }
    return env;
  }
  for (const char* candidate : {MULTIGOAL_INSTALL_DATA_DIR, MULTIGOAL_SOURCE_DATA_DIR}) {
    if (fs::is_directory(fs::path(candidate) / "robots")) return candidate;
  }
  throw DataError(std::string("no multigoal data directory: looked in ") +
                  MULTIGOAL_INSTALL_DATA_DIR + " and " + MULTIGOAL_SOURCE_DATA_DIR +
                  "; set MULTIGOAL_DATA_DIR");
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
  throw DataError("unknown " + noun + " '" + name + "' (known: " + known + ")");
}

}  // namespace multigoal
