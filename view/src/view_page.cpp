#include "multigoal/view/view_page.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::view {

namespace {

using nlohmann::json;

// 0.1 mm and 0.1 mrad are finer than a pixel of the page; they keep a page of three paths and
// 256 goals near 1 MB. Divided (not multiplied by 1e-4), the result is the double nearest the
// decimal, which prints in its few digits.
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

std::string cut(const std::string& text) { return text.substr(0, kMaxText); }

// A path's problem: DataError naming its file, or InvalidArgument naming its label.
[[noreturn]] void badPath(const ViewPath& path, const std::string& problem) {
  if (!path.source.empty()) throw DataError(messageText(path.source) + ": " + problem);
  throw InvalidArgument(messageText(path.label) + ": " + problem);
}

json pose(const kinematics::Pose& X) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(rounded(X.linear()(r, c), 1e4));
  }
  for (int r = 0; r < 3; ++r) out.push_back(rounded(X.translation()[r], 1e4));
  return out;
}

json shape(const collision::Shape& s) {
  json out = {{"type", collision::toString(s.type)}};
  if (s.type == collision::Shape::Type::kBox) {
    out["size"] = {s.size.x(), s.size.y(), s.size.z()};
  } else if (s.type == collision::Shape::Type::kMesh && s.mesh) {
    // To a tenth of a millimetre, as the page draws it.
    json vertices = json::array();
    for (const auto& v : s.mesh->vertices) {
      for (int k = 0; k < 3; ++k) vertices.push_back(rounded(v[k], 1e4));
    }
    json triangles = json::array();
    for (const auto& t : s.mesh->triangles) {
      for (int i : t) triangles.push_back(i);
    }
    out["vertices"] = std::move(vertices);
    out["triangles"] = std::move(triangles);
  } else {
    out["radius"] = s.radius;
    if (s.type != collision::Shape::Type::kSphere) out["length"] = s.length;
  }
  return out;
}

// The moving links' frames (1..6), 12 numbers each, one flat list.
json linkFrames(const kinematics::UrModel& model, const kinematics::Configuration& q) {
  const kinematics::LinkFrames frames = kinematics::forwardKinematics(model, q);
  json out = json::array();
  for (int l = 1; l <= kinematics::kNumJoints; ++l) {
    for (const auto& v : pose(frames[static_cast<std::size_t>(l)])) out.push_back(v);
  }
  return out;
}

json joints(const Eigen::VectorXd& q) {
  json out = json::array();
  for (int j = 0; j < q.size(); ++j) out.push_back(rounded(q[j], 1e5));
  return out;
}

// The path's distinct waypoints, and in `timed` its time-optimal trajectory; badPath for a
// path that cannot be drawn.
trajectory::Waypoints drawable(const kinematics::UrModel& model, const ViewPath& path,
                               std::optional<trajectory::TimeOptimalTrajectory>& timed) {
  for (const auto& w : path.waypoints) {
    if (w.size() != kinematics::kNumJoints) {
      badPath(path, "waypoints of " + std::to_string(w.size()) + " joints, the robot " +
                        model.name + " has " + std::to_string(kinematics::kNumJoints));
    }
    if (!w.allFinite()) badPath(path, "a waypoint is not finite");
    if (!(w.cwiseAbs().maxCoeff() <= 100.0)) badPath(path, "a joint value beyond 100 rad");
  }
  trajectory::Waypoints distinct = trajectory::removeRepeatedWaypoints(path.waypoints);
  if (distinct.size() < 2) badPath(path, "fewer than two distinct waypoints; nothing to draw");
  try {
    timed.emplace(distinct, model.max_velocity, model.max_acceleration);
  } catch (const InvalidArgument& e) {
    badPath(path, e.what());  // too long to time: more phase-plane cells than are held
  }
  return distinct;
}

}  // namespace

void checkViewPath(const kinematics::UrModel& model, const ViewPath& path) {
  std::optional<trajectory::TimeOptimalTrajectory> timed;
  drawable(model, path, timed);
}

std::string viewData(const tasks::Task& task, const tasks::TaskContext& context, std::size_t k,
                     const std::vector<ViewPath>& paths, const ViewOptions& options,
                     std::vector<std::string>* warnings) {
  if (k >= task.queries.size()) {
    throw InvalidArgument("query " + std::to_string(k) + ": the task has " +
                          std::to_string(task.queries.size()) + " queries");
  }
  if (paths.empty()) throw InvalidArgument("view: no path to draw");
  if (paths.size() > kMaxPaths) {
    throw InvalidArgument("view: " + std::to_string(paths.size()) + " paths, more than the " +
                          std::to_string(kMaxPaths) + " a page draws");
  }
  const tasks::Query& query = task.queries[k];
  const kinematics::UrModel& model = context.model;
  const goalsets::GoalSet goals = goalsets::select(tasks::goalSet(task, context, k),
                                                   goalsets::Selection::kAll, 0, 0, query.start);
  // Listed by rank, the closest first; `listed[i]` is goal i's place in the list.
  std::vector<std::size_t> order(goals.size()), listed(goals.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return goals[a].rank < goals[b].rank; });
  if (order.size() > kMaxGoals) order.resize(kMaxGoals);  // the closest
  const std::size_t unlisted = order.size();
  std::fill(listed.begin(), listed.end(), unlisted);
  for (std::size_t i = 0; i < order.size(); ++i) listed[order[i]] = i;

  json data;
  data["title"] = task.name + ", query " + query.id;
  data["warnings"] = json::array();
  data["objects"] = json::array();
  for (const auto& o : task.scenes[static_cast<std::size_t>(query.scene)].objects) {
    data["objects"].push_back({{"id", o.id}, {"shape", shape(o.shape)}, {"pose", pose(o.X_WS)}});
  }
  data["bodies"] = json::array();
  for (const auto& b : context.geometry.bodies) {
    data["bodies"].push_back(
        {{"name", b.name}, {"link", b.link}, {"shape", shape(b.shape)}, {"pose", pose(b.X_LS)}});
  }
  data["goals"] = json::array();
  for (std::size_t i : order) {
    const goalsets::GoalConfiguration& g = goals[i];
    data["goals"].push_back({{"rank", g.rank},
                             {"branch", g.ik_index},
                             {"equivalent", g.equivalent_index},
                             {"q", joints(g.q)},
                             {"frames", linkFrames(model, g.q)}});
  }

  data["paths"] = json::array();
  // The motion drawn is the checked one: its blends passed by the exact referee of the query's
  // world (shrunk where they touch). A path in collision is drawn as given, and says so.
  const collision::PathReferee referee(tasks::collisionWorld(task, context, k));
  for (const ViewPath& path : paths) {
    std::optional<trajectory::TimeOptimalTrajectory> timed;
    const trajectory::Waypoints distinct = drawable(model, path, timed);
    const double off_start = (distinct.front() - query.start).norm();
    if (off_start > 1e-6) {
      const std::string w = messageText(path.source.empty() ? path.label : path.source) +
                            ": does not start at the query's start (" + formatFixed(off_start, 3) +
                            " rad away)";
      data["warnings"].push_back(w);
      if (warnings) warnings->push_back(w);
    }
    collision::CheckedTrajectory checked = collision::checkedTimeOptimal(
        referee, distinct, model.max_velocity, model.max_acceleration);
    if (checked.trajectory) {
      timed = std::move(checked.trajectory);
    } else {
      const std::string w = messageText(path.source.empty() ? path.label : path.source) +
                            ": in collision (" + checked.problem + "); its motion is not checked";
      data["warnings"].push_back(w);
      if (warnings) warnings->push_back(w);
    }
    const trajectory::TimeOptimalTrajectory& trajectory = *timed;
    const double duration = trajectory.duration();
    const double rate = std::min(
        options.rate_hz, static_cast<double>(options.max_frames - 1) / std::max(duration, 1e-9));
    json times = json::array(), q = json::array(), frames = json::array(), tcp = json::array();
    for (const auto& s : trajectory.sampleAtRate(rate)) {
      times.push_back(rounded(s.t, 1e4));
      q.push_back(joints(s.q));
      frames.push_back(linkFrames(model, s.q));
      const Eigen::Vector3d p =
          (kinematics::flangePose(model, s.q) * context.tool.X_FT).translation();
      tcp.push_back({rounded(p.x(), 1e4), rounded(p.y(), 1e4), rounded(p.z(), 1e4)});
    }

    const std::size_t nearest = goals.nearest(distinct.back());
    const double off_goal = (goals[nearest].q - distinct.back()).norm();
    const bool at_goal = off_goal <= 1e-6;
    json figures = json::array();
    for (const auto& [name, value] : path.figures) figures.push_back({cut(name), cut(value)});
    figures.push_back({"path length", formatFixed(trajectory::pathLength(distinct), 3) + " rad"});
    figures.push_back(
        {"execution time",
         formatFixed(duration, 3) + (checked.problem.empty() ? " s (time-optimal, checked)"
                                                             : " s (time-optimal, in collision)")});
    const auto& g = goals[nearest];
    figures.push_back(
        {"goal", at_goal
                     ? "rank " + std::to_string(g.rank) + " of " + std::to_string(goals.size()) +
                           " (IK branch " + std::to_string(g.ik_index) + ", equivalent " +
                           std::to_string(g.equivalent_index) + ")"
                     : "none: ends " + formatFixed(off_goal, 3) + " rad from the nearest goal"});
    data["paths"].push_back(
        {{"label", cut(path.label)},
         {"figures", figures},
         {"reached_goal",
          at_goal && listed[nearest] != unlisted ? static_cast<long>(listed[nearest]) : -1L},
         {"times", times},
         {"q", q},
         {"frames", frames},
         {"tcp", tcp}});
  }
  // Text that is not UTF-8 (a task's name from its file) is written with U+FFFD.
  return data.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string viewerBundlePath() {
  std::error_code ec;
  if (const char* env = std::getenv("MULTIGOAL_VIEWER_JS"); env && *env) {
    if (!std::filesystem::is_regular_file(env, ec)) {
      throw DataError(std::string("MULTIGOAL_VIEWER_JS=") + env + " is not a file");
    }
    return env;
  }
  // Installed beside the prefix's data (DATA/view/viewer.js, wherever the prefix was moved,
  // whatever $MULTIGOAL_DATA_DIR says); for a program of the build tree, the build's.
  std::vector<std::string> candidates;
  for (const std::string& data : dataDirectoryCandidates()) {
    candidates.push_back((std::filesystem::path(data) / "view" / "viewer.js").string());
  }
  if (runsFromBuildTree()) candidates.emplace_back(MULTIGOAL_VIEWER_BUILD_JS);
  std::string looked;
  for (const auto& c : candidates) {
    if (std::filesystem::is_regular_file(c, ec)) return c;
    looked += (looked.empty() ? "" : ", ") + c;
  }
  throw DataError("no viewer script for the 3D page: looked in " + looked +
                  " (the build bundles it where scripts/setup-deps has run npm ci in view/web, "
                  "and `cmake --install` installs it beside the data)");
}

void writeViewPage(const std::string& path, const std::string& data_json) {
  const std::string bundle_path = viewerBundlePath();
  std::ifstream in(bundle_path, std::ios::binary);
  const std::string bundle((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw DataError(bundle_path + ": cannot read the viewer script");
  // The data sits in a JSON script element, which only "</" could end early: JSON allows every
  // '<' as \u003c, and none is left. The bundle is checked to hold no closing tag either.
  std::string data;
  data.reserve(data_json.size());
  for (char c : data_json) {
    if (c == '<') {
      data += "\\u003c";
    } else {
      data += c;
    }
  }
  std::string lower(bundle);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos) {
    throw DataError(bundle_path + ": the viewer script holds '</script'; it cannot be inlined");
  }
  AtomicFile file(path);
  file.stream() << R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>multigoal view</title>
<style>
html, body { margin: 0; height: 100%; font: 12px/1.3 system-ui, sans-serif; color: #222; }
#view { position: absolute; inset: 0 0 44px 0; width: 100%; height: calc(100% - 44px); display: block; }
#panel { position: absolute; top: 8px; left: 8px; max-width: 330px; max-height: calc(100% - 70px);
  overflow: auto; background: rgba(255,255,255,0.88); padding: 6px 10px; border-radius: 6px; }
#panel h1 { font-size: 14px; margin: 2px 0 4px; } #panel h2 { font-size: 12px; margin: 5px 0 1px; }
#panel th { text-align: left; font-weight: 500; padding-right: 8px; vertical-align: top; }
.swatch { display: inline-block; width: 10px; height: 10px; margin-right: 6px; border-radius: 2px; }
.joints { font-family: ui-monospace, monospace; white-space: pre; }
.warning { color: #b00020; margin: 2px 0; }
#bar { position: absolute; left: 0; right: 0; bottom: 0; height: 44px; display: flex; gap: 10px;
  align-items: center; padding: 0 10px; background: #fafaf7; border-top: 1px solid #ddd; }
#slider { flex: 1; } #clock { font-family: ui-monospace, monospace; min-width: 120px; }
</style>
</head>
<body>
<canvas id="view"></canvas>
<div id="panel"></div>
<div id="bar">
<button id="play" type="button">Play</button>
<input id="slider" type="range" min="0" max="1000" value="0" aria-label="time">
<span id="clock"></span>
<label>speed <select id="speed"><option value="0.25">0.25x</option><option value="0.5">0.5x</option>
<option value="1" selected>1x</option><option value="2">2x</option></select></label>
<label>goals <select id="goals"><option value="near" selected>reached and 8 closest</option>
<option value="all">all</option><option value="none">none</option>
<option value="one">one, by rank (or click a ghost)</option></select></label>
<label>rank <input id="goal-rank" type="number" min="1" value="1" step="1" style="width: 4em"></label>
</div>
<script type="application/json" id="multigoal-data">)"
                << data << "</script>\n<script>\n"
                << bundle << "\n</script>\n</body>\n</html>\n";
  file.commit();
}

}  // namespace multigoal::view
