#pragma once
/// \file
/// \brief The 3D page of a query (`multigoal view`): one self-contained HTML file holding the
/// three.js viewer (view/web, bundled by the build) and the data it draws: the scene's objects,
/// the robot's and the tool's collision bodies (the checker's own data), the goal set as ghost
/// arms ranked by distance to the start, and each path sampled along its time-optimal
/// trajectory. The kinematics stay here: the page gets every link frame of every frame it
/// draws, and the tool centre point's trace.

#include <string>
#include <utility>
#include <vector>

#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path.h"

namespace multigoal::view {

/// \brief A path to draw: its label, its waypoints and the figures to show beside it (name,
/// value), for example those of the run that planned it.
struct ViewPath {
  std::string label;
  trajectory::Waypoints waypoints;
  std::vector<std::pair<std::string, std::string>> figures;
  /// \brief The file the path came from: errors about the path name it and are DataError;
  /// empty for a path given in memory (errors name the label, InvalidArgument).
  std::string source;
};

struct ViewOptions {
  double rate_hz = 30.0;         ///< Frames a second of execution time.
  std::size_t max_frames = 900;  ///< Per path: a longer trajectory is drawn at a lower rate.
};

/// \brief At most this many paths on a page (each is an arm and up to 900 frames), and labels
/// and figures of at most kMaxText bytes (longer ones are cut): a page stays a few MB.
inline constexpr std::size_t kMaxPaths = 8;
inline constexpr std::size_t kMaxText = 200;
/// \brief The goals drawn: the closest this many of a larger set (each about 500 bytes).
inline constexpr std::size_t kMaxGoals = 512;

/// \brief The page's data for query `k`, as JSON text. Adds the path's length, execution time
/// (time-optimal, the robot's limits) and the rank of the goal it ends at to its figures.
/// Throws InvalidArgument for no path or more than kMaxPaths, a query out of range, and a path
/// of the wrong joint count, of fewer than two distinct waypoints, with a value that is not
/// finite or beyond 100 rad, or too long to time (DataError naming the file for a path with a
/// `source`). A path that does not start at the query's start is drawn with a warning, which
/// is also appended to `warnings` (when given), one line each. Text from a label or figure is
/// written to messages with control characters as '?'.
std::string viewData(const tasks::Task& task, const tasks::TaskContext& context, std::size_t k,
                     const std::vector<ViewPath>& paths, const ViewOptions& options = {},
                     std::vector<std::string>* warnings = nullptr);

/// \brief Throws as viewData does for a path it cannot draw (of the wrong joint count, of fewer
/// than two distinct waypoints, with a value that is not finite or beyond 100 rad, or too long
/// to time): for a caller that draws what it can of several paths.
void checkViewPath(const kinematics::UrModel& model, const ViewPath& path);

/// \brief The viewer script the build bundled: $MULTIGOAL_VIEWER_JS when set (DataError when it
/// is not a file), else the one installed beside the data (view/viewer.js of each of
/// dataDirectoryCandidates()), else, for a program of the build tree, the build's. Throws
/// DataError naming each place looked in when there is none (npm ci in view/web, as
/// scripts/setup-deps does, and a rebuild make it).
std::string viewerBundlePath();

/// \brief Writes the page (the viewer and `data_json`) to `path` atomically.
void writeViewPage(const std::string& path, const std::string& data_json);

}  // namespace multigoal::view
