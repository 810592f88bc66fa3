#include "bindings.h"

#include <initializer_list>
#include <string>
#include <vector>

#include "arguments.h"
#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"

namespace multigoal::python {
namespace {

// A scene object added after the checks every scene reader makes: a new, non-empty id, its
// lengths positive and within 1000 m, its pose within 1000 m.
void addObject(collision::Scene& s, const char* kind, const std::string& id,
               std::initializer_list<double> lengths, const char* what, collision::Shape shape,
               const py::handle& at) {
  const std::string named = std::string(kind) + " '" + id + "'";
  if (id.empty()) throw InvalidArgument(std::string(kind) + ": an object needs an id");
  if (s.find(id) >= 0) throw InvalidArgument("object '" + id + "': id already used");
  for (double v : lengths) {
    if (!(v > 0.0) || !(v <= collision::kMaxExtent)) {
      throw InvalidArgument(named + ": " + what + " must be positive and at most 1000 m");
    }
  }
  s.objects.push_back({id, shape, placed(at, named + " pose")});
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<collision::Scene>(m, "Scene",
                               "Scene objects for the collision world: from a YAML scene file "
                               "or added here (sizes in metres, poses as for ik).")
      .def(py::init([](const std::string& name) {
             collision::Scene s;
             s.name = name;
             return s;
           }),
           py::arg("name") = "python")
      .def_static("load", &collision::loadScene, py::arg("path"),
                  "A scene file: multigoal's YAML (objects: - {id, shape, size | radius, "
                  "length, position, orientation [w, x, y, z]}), a MoveIt planning scene in YAML "
                  "(world.collision_objects, as ros2 topic echo writes it) or MoveIt's .scene "
                  "text.")
      .def(
          "add_box",
          [](collision::Scene& s, const py::handle& id, const py::handle& size_arg,
             const py::handle& at) {
            const auto size =
                py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(size_arg);
            if (!size || size.ndim() != 1 || size.shape(0) != 3) {
              throw InvalidArgument("box '" + textArg(id, "id") + "': size " + shown(size_arg) +
                                    " is not 3 numbers");
            }
            addObject(s, "box", textArg(id, "id"), {size.at(0), size.at(1), size.at(2)}, "sizes",
                      collision::Shape::box(size.at(0), size.at(1), size.at(2)), at);
          },
          py::arg("id"), py::arg("size"), py::arg("pose"))
      .def(
          "add_sphere",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            addObject(s, "sphere", textArg(id, "id"), {radius}, "radius",
                      collision::Shape::sphere(radius), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("pose"))
      .def(
          "add_cylinder",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& length_arg, const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            const double length = numberArg(length_arg, "length");
            addObject(s, "cylinder", textArg(id, "id"), {radius, length}, "radius and length",
                      collision::Shape::cylinder(radius, length), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("length"), py::arg("pose"),
          "A cylinder along its frame's z axis, centred on its origin.")
      .def(
          "add_capsule",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& length_arg, const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            const double length = numberArg(length_arg, "length");
            addObject(s, "capsule", textArg(id, "id"), {radius, length}, "radius and length",
                      collision::Shape::capsule(radius, length), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("length"), py::arg("pose"),
          "A capsule: a segment of `length` along its frame's z axis, centred on its origin, "
          "swept by a ball of `radius`.")
      .def_property_readonly("objects",
                             [](const collision::Scene& s) {
                               std::vector<std::string> ids;
                               for (const auto& o : s.objects) ids.push_back(o.id);
                               return ids;
                             })
      .def("__len__", [](const collision::Scene& s) { return s.objects.size(); });
}

}  // namespace multigoal::python
