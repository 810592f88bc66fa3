#pragma once
/// \file
/// \brief Where multigoal finds its data (robots, joint-limit profiles, tasks).

#include <string>
#include <vector>

namespace multigoal {

/// \brief The data directory: $MULTIGOAL_DATA_DIR when set, else the installed data directory
/// when it exists, else the source tree's data/ folder. Throws DataError when none exists.
std::string dataDirectory();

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
