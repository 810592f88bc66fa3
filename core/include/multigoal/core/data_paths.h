#pragma once
/// \file
/// \brief Where multigoal finds its data (robots, joint-limit profiles, tasks).

#include <optional>
#include <string>
#include <vector>

namespace multigoal {

/// \brief The data directory: $MULTIGOAL_DATA_DIR when set and not empty (DataError when it is
/// not a directory; a relative one is taken from the working directory of each call), else
/// installedDataDirectory(). Throws DataError naming every place looked in when
/// none holds data.
std::string dataDirectory();

/// \brief Where the data directory is looked for without $MULTIGOAL_DATA_DIR, in order. For a
/// program built against an installed CMake package, that package's PREFIX/share/multigoal; for
/// the installed `multigoal` command (PREFIX/bin) or Python module
/// (PREFIX/lib/pythonX.Y/dist-packages), the one of the prefix it runs from, wherever the prefix
/// was moved: those alone, so that nothing leads an installed copy back to the build machine's
/// trees. Else, for a program of the build tree, the source tree's data/; else the prefix
/// configured at build time.
std::vector<std::string> dataDirectoryCandidates();

/// \brief Whether the running program or module is one of this build tree's.
bool runsFromBuildTree();

/// \brief The first of dataDirectoryCandidates() that holds a robots/ folder. None: nullopt,
/// and `looked` (when given) gets each place with why it was passed over, comma-separated.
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
