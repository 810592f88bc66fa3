#include "multigoal/tasks/task.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/core/yaml_reader.h"
#include "multigoal/goalsets/goal_region.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::tasks {

double quantise(double value) {
  const double q = std::round(value * 1e9) / 1e9;
  return q == 0.0 ? 0.0 : q;  // no negative zero
}

Configuration quantise(const Configuration& q) {
  Configuration out;
  for (int i = 0; i < kinematics::kNumJoints; ++i) out[i] = quantise(q[i]);
  return out;
}

Pose quantise(const Pose& pose) {
  Eigen::Quaterniond quat(pose.linear());
  if (quat.w() < 0.0) quat.coeffs() *= -1.0;
  const Eigen::Vector3d p = pose.translation();
  return kinematics::poseFromPositionQuaternion(quantise(p.x()), quantise(p.y()), quantise(p.z()),
                                                quantise(quat.w()), quantise(quat.x()),
                                                quantise(quat.y()), quantise(quat.z()));
}

Task loadTask(const std::string& path) {
  const YamlFile file(path);
  const YamlNode& root = file.root();
  Task t;
  t.source = path;
  t.name = file.text(file.required(root, "", "name"), "name");
  t.robot = file.text(file.required(root, "", "robot"), "robot");
  t.tool = file.text(file.required(root, "", "tool"), "tool");
  t.profile = file.text(file.required(root, "", "profile"), "profile");
  if (root["generator"]) t.generator = file.text(root["generator"], "generator");
  const YamlNode scenes = file.required(root, "", "scenes");
  if (!scenes.isSequence() || scenes.size() == 0) {
    file.fail(scenes, "scenes", "expected a non-empty list of scenes");
  }
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const std::string where = "scenes[" + std::to_string(s) + "]";
    const YamlNode scene = scenes[s];
    if (!scene.isMap() || !scene["file"]) {
      t.scenes.push_back(collision::readScene(file, scene, where + "."));
      continue;
    }
    // A scene file (any format loadScene reads), relative to the task file's directory.
    if (scene["objects"]) file.fail(scene, where, "give objects or a file, not both");
    const std::string named = file.text(scene["file"], where + ".file");
    if (named.empty()) file.fail(scene["file"], where + ".file", "empty");
    std::filesystem::path scene_path = named;
    if (scene_path.is_relative()) {
      scene_path = std::filesystem::path(path).parent_path() / scene_path;
    }
    collision::Scene loaded;
    try {
      loaded = collision::loadScene(scene_path.string());
    } catch (const DataError& e) {
      file.fail(scene["file"], where + ".file '" + named + "'", e.what());
    }
    if (scene["name"]) loaded.name = file.text(scene["name"], where + ".name");
    t.scenes.push_back(std::move(loaded));
  }
  const YamlNode queries = file.required(root, "", "queries");
  if (!queries.isSequence()) file.fail(queries, "queries", "expected a list of queries");
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const YamlNode node = queries[k];
    const std::string at = "queries[" + std::to_string(k) + "]";
    Query q;
    q.id = node["id"] ? file.text(node["id"], at + ".id") : std::to_string(k);
    const std::string named = "query '" + q.id + "'";
    if (node["scene"]) {
      const double s = file.number(node["scene"], named + ".scene");
      if (s != std::floor(s) || s < 0 || s >= static_cast<double>(t.scenes.size())) {
        file.fail(node["scene"], named + ".scene",
                  "no scene " + node["scene"].scalar() + " (the task has " +
                      std::to_string(t.scenes.size()) + ")");
      }
      q.scene = static_cast<int>(s);
    }
    q.start = file.vector(file.required(node, named, "start"), named + ".start",
                          kinematics::kNumJoints, true);
    const YamlNode goal = file.required(node, named, "goal");
    const YamlNode poses = file.required(goal, named + ".goal", "poses");
    if (!poses.isSequence() || poses.size() == 0) {
      file.fail(poses, named + ".goal.poses", "expected a non-empty list of poses");
    }
    for (std::size_t p = 0; p < poses.size(); ++p) {
      const std::string pat = named + ".goal.poses[" + std::to_string(p) + "]";
      goalsets::GoalPose gp;
      file.required(poses[p], pat, "position");
      file.required(poses[p], pat, "orientation");
      gp.X_WT = collision::readPose(file, poses[p], pat);
      if (poses[p]["branch"]) {
        const double b = file.number(poses[p]["branch"], pat + ".branch");
        if (b != std::floor(b) || b < 0 || b > 7) {
          file.fail(poses[p]["branch"], pat + ".branch", "must be an integer in 0..7");
        }
        gp.branch = static_cast<int>(b);
      }
      q.goal_poses.push_back(gp);
      if (const std::string why = repeatedGoalPose(q.goal_poses); !why.empty()) {
        file.fail(poses[p], pat, why);
      }
    }
    if (goal["region"]) {
      const YamlNode region = goal["region"];
      q.has_region = true;
      q.region.nominal = collision::readPose(file, region, named + ".goal.region");
      Eigen::Vector3d axis = file.vector(file.required(region, named + ".goal.region", "free_axis"),
                                         named + ".goal.region.free_axis", 3);
      // Scaled by a power of two before the norm (exact): large components must not overflow it.
      const double scale = axis.cwiseAbs().maxCoeff();
      if (!(scale > 0.0)) file.fail(region, named + ".goal.region", "zero free_axis");
      axis = kinematics::powerOfTwoScaled(axis);
      q.region.free_axis_W = axis.normalized();
      // The continuous optimiser keeps the tool's y axis along it (a vine cut's cane).
      if (q.region.nominal.linear().col(1).cross(q.region.free_axis_W).norm() > 1e-3) {
        file.fail(region["free_axis"], named + ".goal.region.free_axis",
                  "not the region pose's tool y axis (a region turns the tool about its own y "
                  "axis)");
      }
      if (const std::string why = regionProblem(q); !why.empty()) {
        file.fail(region, named + ".goal.region", why);
      }
    }
    if (node["allowed_contacts"]) {
      const YamlNode list = node["allowed_contacts"];
      if (!list.isSequence()) file.fail(list, named + ".allowed_contacts", "expected pairs");
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].isSequence() || list[i].size() != 2) {
          file.fail(list[i], named + ".allowed_contacts", "expected a pair [body, object]");
        }
        const std::string object = file.text(list[i][1], named + ".allowed_contacts");
        if (t.scenes[static_cast<std::size_t>(q.scene)].find(object) < 0) {
          file.fail(list[i], named + ".allowed_contacts", "no scene object '" + object + "'");
        }
        q.allowed_contacts.emplace_back(file.text(list[i][0], named + ".allowed_contacts"), object);
      }
    }
    t.queries.push_back(q);
  }
  return t;
}

Task task(const std::string& name_or_path) {
  return loadTask(resolveDataFile("tasks", name_or_path));
}

Task singleQueryTask(const std::string& robot, const std::string& tool, const std::string& profile,
                     collision::Scene scene, const Configuration& start,
                     std::vector<goalsets::GoalPose> goal_poses) {
  if (!start.allFinite()) throw InvalidArgument("start: a joint value is not finite");
  if (goal_poses.empty()) throw InvalidArgument("no goal pose given");
  for (std::size_t i = 0; i < goal_poses.size(); ++i) {
    const int b = goal_poses[i].branch;
    if (b < -1 || b > 7) {
      throw InvalidArgument("goal pose " + std::to_string(i) + ": branch " + std::to_string(b) +
                            " is not -1 (every branch) or 0..7");
    }
  }
  if (const std::string why = repeatedGoalPose(goal_poses); !why.empty()) {
    throw InvalidArgument(why);
  }
  Task t;
  t.name = scene.name.empty() ? "scene" : scene.name;
  t.robot = robot;
  t.tool = tool;
  t.profile = profile;
  t.generator = "single query";
  t.scenes.push_back(std::move(scene));
  Query q;
  q.id = "0";
  q.start = start;
  q.goal_poses = std::move(goal_poses);
  t.queries.push_back(std::move(q));
  return t;
}

TaskContext loadContext(const Task& t) {
  TaskContext c{kinematics::urModel(t.robot), {}, collision::tool(t.tool), {}};
  // Each file is sound alone; these two checks are about the combination the task names, so
  // the task and the file named are both in the message (a data error, not a misuse).
  const std::string task_file = t.source.empty() ? t.name : t.source;
  try {
    c.geometry = collision::withTool(collision::robotGeometry(c.model.name), c.tool);
  } catch (const InvalidArgument& e) {
    throw DataError(task_file + ": tool " + resolveDataFile("tools", t.tool) + ": " + e.what());
  }
  try {
    c.limits = goalsets::intersect(goalsets::jointLimitProfile(t.profile), c.model);
  } catch (const InvalidArgument& e) {
    throw DataError(task_file + ": profile " + resolveDataFile("profiles", t.profile) + ": " +
                    e.what());
  }
  return c;
}

collision::CollisionWorld collisionWorld(const Task& t, const TaskContext& c, std::size_t k) {
  const Query& q = t.queries.at(k);
  collision::CollisionWorld world(c.model, c.geometry,
                                  t.scenes.at(static_cast<std::size_t>(q.scene)), c.limits);
  world.setAllowedContacts(q.allowed_contacts);
  if (!world.staticContacts().empty()) {
    std::string touching;
    for (const auto& contact : world.staticContacts()) {
      touching += (touching.empty() ? "" : ", ") + messageText(contact.body) + " - " +
                  messageText(contact.other);
    }
    const auto& first = world.staticContacts().front();
    throw DataError((t.source.empty() ? t.name : t.source) + ": query '" + q.id +
                    "': the robot's base touches the scene whatever the arm does (" + touching +
                    "): allow it (a task's allowed_contacts: [" + messageText(first.body) + ", " +
                    messageText(first.other) + "], or --allow " + messageText(first.body) + ":" +
                    messageText(first.other) + ") or move the object");
  }
  return world;
}

std::string repeatedGoalPose(const std::vector<goalsets::GoalPose>& poses) {
  for (std::size_t j = 1; j < poses.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (poses[i].branch == poses[j].branch && poses[i].X_WT.matrix() == poses[j].X_WT.matrix()) {
        return "goal pose " + std::to_string(j) + " repeats goal pose " + std::to_string(i) +
               " (the same pose and IK branch)";
      }
    }
  }
  return "";
}

std::string regionProblem(const Query& q) {
  if (!q.has_region) return "";
  goalsets::GoalRegion region;
  region.nominal = q.region.nominal;
  region.free_axis_W = q.region.free_axis_W;
  for (std::size_t i = 0; i < q.goal_poses.size(); ++i) {
    const Pose& X = q.goal_poses[i].X_WT;
    if (region.contains(X, kOnRegionTolerance)) continue;
    const double off = (X.translation() - region.nominal.translation()).norm();
    return "goal pose " + std::to_string(i) + " is not on the goal region (" +
           (off > kOnRegionTolerance
                ? formatDouble(off) + " m from its origin"
                : std::string("turned about another axis than its free axis")) +
           ")";
  }
  return "";
}

void validateStarts(const Task& t, const TaskContext& c) {
  for (std::size_t k = 0; k < t.queries.size(); ++k) {
    const std::string why = collision::startProblem(collisionWorld(t, c, k), t.queries[k].start);
    if (!why.empty()) {
      throw DataError((t.source.empty() ? t.name : t.source) + ": query '" + t.queries[k].id +
                      "': " + why);
    }
  }
}

goalsets::GoalSet goalSet(const Task& t, const TaskContext& c, std::size_t k) {
  const Query& q = t.queries.at(k);
  goalsets::GoalSet set =
      goalsets::computeGoalConfigurations(c.model, c.limits, q.goal_poses, c.tool.X_FT);
  if (set.empty()) {
    throw std::domain_error((t.source.empty() ? t.name : t.source) + ": query '" + q.id +
                            "': none of its " + std::to_string(q.goal_poses.size()) +
                            " goal poses is reachable (no IK solution within the profile)");
  }
  return set;
}

}  // namespace multigoal::tasks
