#include "bindings.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "loaded_task.h"
#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/scene.h"
#include "multigoal/tasks/task.h"

namespace multigoal::python {

void bindTask(py::module_& m) {
  py::class_<LoadedTask, std::shared_ptr<LoadedTask>>(
      m, "Task", "A task: robot, tool, joint-limit profile, scenes and queries.")
      .def(py::init(&loadTask), py::arg("name_or_path"), "A task by name (cubicle, vine) or file.")
      .def_static("build", &buildTask, py::arg("robot"), py::arg("tool"), py::arg("profile"),
                  py::arg("scene"), py::arg("start"), py::arg("goal_poses"),
                  py::arg("branches") = std::vector<int>{}, py::arg("region") = py::none(),
                  py::arg("region_samples") = 0, py::arg("seed") = 1,
                  py::arg("allowed_contacts") = std::vector<std::pair<std::string, std::string>>{},
                  py::arg("base") = py::none(), py::arg("base_frame") = "dh",
                  "A task of one query (index 0) from its parts: robot, tool and profile by "
                  "name or file, a Scene, the start and the tool centre point's goal poses "
                  "(each a 4x4 matrix or (position, quaternion w x y z)), optionally the IK "
                  "branch each is to be reached with (-1: every branch). `region` = (nominal "
                  "pose, free axis) makes it a goal region (the pose turned about the axis, its "
                  "tool y axis, as a vine cut: the continuous optimiser ends anywhere on it), "
                  "`region_samples` "
                  "goal poses drawn from it with `seed` are added, and `allowed_contacts` "
                  "lists (robot or tool body, scene object) pairs that may touch (a cutter and "
                  "its cane). The scene, poses and region are in the scene's frame; `base` "
                  "places the robot in it as from_request's does (default: the robot's DH base "
                  "at the scene's origin, as the project's own scenes are).")
      .def(
          "region",
          [](const LoadedTask& t, const py::handle& query) -> py::object {
            const auto& q = t.query(queryArg(query));
            if (!q.has_region) return py::none();
            return py::make_tuple(Eigen::Matrix4d(q.region.nominal.matrix()),
                                  Eigen::Vector3d(q.region.free_axis_W));
          },
          py::arg("query"), "The query's goal region as (nominal pose 4x4, free axis), or None.")
      .def_static("from_request", &requestTask, py::arg("robot"), py::arg("tool"),
                  py::arg("profile"), py::arg("scene"), py::arg("request"),
                  py::arg("base") = py::none(), py::arg("base_frame") = "base_link",
                  "A task of one query from a MoveIt MotionPlanRequest YAML file (as `plan "
                  "--request`): its start, and each goal as a pose goal (a joint goal becomes "
                  "its tool pose, so the query gets that pose's whole goal set), in `scene`: a "
                  "Scene, or a scene file's name, whose robot_state is the start where the "
                  "request names none. "
                  "`base` places the robot in the scene (a 4x4 matrix or (position, quaternion "
                  "w x y z)) by its `base_frame`: base_link (the URDF's, MoveIt's planning frame: "
                  "the default, as for every MoveIt input) or dh (the DH and controller frame, "
                  "base_link turned by pi about z).")
      .def_property_readonly("name", [](const LoadedTask& t) { return t.task.name; })
      .def_property_readonly("robot", [](const LoadedTask& t) { return t.task.robot; })
      .def("__len__", [](const LoadedTask& t) { return t.task.queries.size(); })
      .def(
          "start",
          [](const LoadedTask& t, const py::handle& query) {
            return Eigen::VectorXd(t.query(queryArg(query)).start);
          },
          py::arg("query"))
      .def(
          "goal_set",
          [](const LoadedTask& t, const py::handle& query, const py::handle& goals,
             const py::handle& select, const py::handle& seed, const py::handle& collision_free,
             const py::handle& checker) {
            py::list out;
            const auto set = prepared(t, query, goals, select, seed, collision_free, checker).goals;
            for (std::size_t i = 0; i < set.size(); ++i) {
              out.append(goalDict(set[i], static_cast<int>(i)));
            }
            return out;
          },
          py::arg("query"), py::arg("goals") = "all", py::arg("select") = "closest",
          py::arg("seed") = 1, py::arg("collision_free") = true, py::arg("checker") = "spheres",
          "The goal configurations plan() hands the planner for the same arguments: N (or "
          "'all') of the query's (collision_free: only those valid by the checker) closest to "
          "the start or at random with the run's seed, each a dict of q, pose, ik_index, "
          "equivalent_index and rank.")
      .def(
          "check",
          [](const LoadedTask& t, const py::handle& query, const py::handle& q) {
            const long k = queryArg(query);
            t.query(k);
            const auto world =
                tasks::collisionWorld(t.task, t.context, static_cast<std::size_t>(k));
            const auto report = world.check(configuration(q, "q"));
            py::list contacts;
            for (const auto& c : report.contacts) contacts.append(py::make_tuple(c.body, c.other));
            return py::make_tuple(report.valid, report.describe(), contacts);
          },
          py::arg("query"), py::arg("q"),
          "(valid, 'valid' or why not, [(body, other), ...]) for q in the query's scene.");
}

}  // namespace multigoal::python
