#pragma once
/// \file
/// \brief Where multigoal finds its data (robots, joint-limit profiles, tasks).

#include <optional>
#include <string>
#include <vector>

namespace multigoal {

/// \brief The data directory: $MULTIGOAL_DATA_DIR when set (DataError when it is not a
/// directory), else installedDataDirectory(). Throws DataError naming every place looked in when
/// none holds data.
std::string dataDirectory();

/// \brief The data directory found without $MULTIGOAL_DATA_DIR: the first of these that holds a
/// robots/ folder. For a program built against an installed CMake package, that package's
/// PREFIX/share/multigoal; for the installed `multigoal` command (PREFIX/bin) or Python module
/// (PREFIX/lib/pythonX.Y/dist-packages), the one of the prefix it runs from, wherever the prefix
/// was moved; for one of the build tree, the source tree's data/; then the prefix configured at
/// build time, then the source tree's data/. None: nullopt, and `looked` (when given) gets the
/// places looked in, comma-separated.
std::optional<std::string> installedDataDirectory(std::string* looked = nullptr);

/// \brief Before a reader opens `path`: throws DataError "PATH: is a directory, not a file" or
/// "PATH: is not a regular file" (a FIFO or a device, whose read would block or never end); a
/// missing path is left to the open.
void requireRegularFile(const std::string& path);

/// \brief Resolves a named data file: NAME (for example "ur5") becomes
/// DATA/SUBDIR/NAME.yaml; a NAME that contains '/' or ends in ".yaml" is taken as a path.
/// Throws DataError naming the known entries when a short name is unknown.
std::string resolveDataFile(const std::string& subdir, const std::string& name);

/// \brief The short names (file stems) of the .yaml files in DATA/SUBDIR, sorted.
std::vector<std::string> listDataNames(const std::string& subdir);

}  // namespace multigoal
