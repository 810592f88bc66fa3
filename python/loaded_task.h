#pragma once
/// \file
/// \brief The Python module's task: a task and its loaded context, from a task file or built
/// from its parts (Task.build, Task.from_request), and a query of it prepared for a run.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "multigoal/collision/scene.h"
#include "multigoal/planners/query.h"
#include "multigoal/tasks/task.h"

namespace multigoal::python {

/// A task and its loaded context: what every call on a query needs.
struct LoadedTask {
  tasks::Task task;
  tasks::TaskContext context;

  /// The query `k`; else InvalidArgument "query K: the task has N queries (0..N-1)".
  const tasks::Query& query(long k) const;
};

/// A task by name (cubicle, vine) or file, with its context loaded.
std::shared_ptr<LoadedTask> loadTask(const std::string& name_or_path);

/// A task of one query built from its parts (the Python way to plan without a task file).
std::shared_ptr<LoadedTask> buildTask(
    const std::string& robot, const std::string& tool, const std::string& profile,
    const collision::Scene& scene, const py::handle& start, const py::sequence& goal_poses,
    const std::vector<int>& branches, const py::handle& region_of,
    const py::handle& region_samples_arg, const py::handle& seed_arg,
    const std::vector<std::pair<std::string, std::string>>& allowed_contacts,
    const py::handle& base, const std::string& base_frame);

/// A task of one query from a MoveIt MotionPlanRequest, as `plan --request` builds it: the
/// scene seen from the robot's DH base, placed by `base` (the pose of `base_frame` in the scene).
/// `scene` is a Scene, or a scene file's name (whose robot_state is the start where the request
/// names none).
std::shared_ptr<LoadedTask> requestTask(const std::string& robot, const std::string& tool,
                                        const std::string& profile, const py::handle& scene,
                                        const std::string& request, const py::handle& base,
                                        const std::string& base_frame);

/// The query prepared as `multigoal plan` prepares it: the same goals for the same choice
/// (plan() and Task.goal_set); each argument checked, a bad one an InvalidArgument naming it.
planners::PreparedQuery prepared(const LoadedTask& t, const py::handle& query,
                                 const py::handle& goals_arg, const py::handle& select_arg,
                                 const py::handle& seed_arg, const py::handle& collision_free,
                                 const py::handle& checker_arg);

}  // namespace multigoal::python
