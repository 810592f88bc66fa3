#include "bindings.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "loaded_task.h"
#include "multigoal/core/errors.h"
#include "multigoal/view/view_page.h"

namespace multigoal::python {

void bindView(py::module_& m) {
  m.def(
      "view",
      [](const LoadedTask& t, const py::handle& query, const py::handle& paths_arg,
         const py::handle& out_arg, const py::handle& labels_arg) {
        const long k = queryArg(query);
        t.query(k);
        const std::string out = textArg(out_arg, "out");
        if (!py::isinstance<py::list>(paths_arg)) {
          throw InvalidArgument("paths: " + shown(paths_arg) + " is not a list of N x 6 arrays");
        }
        const auto paths = py::reinterpret_borrow<py::list>(paths_arg);
        std::optional<std::vector<std::string>> labels;
        if (!labels_arg.is_none()) {
          if (!py::isinstance<py::list>(labels_arg) && !py::isinstance<py::tuple>(labels_arg)) {
            throw InvalidArgument("labels: " + shown(labels_arg) + " is not a list of strings");
          }
          labels.emplace();
          for (const auto& l : py::reinterpret_borrow<py::sequence>(labels_arg)) {
            labels->push_back(textArg(l, "labels"));
          }
        }
        if (labels && labels->size() != paths.size()) {
          throw InvalidArgument("labels: " + std::to_string(labels->size()) + " labels for " +
                                std::to_string(paths.size()) + " paths");
        }
        std::vector<view::ViewPath> drawn;
        for (std::size_t i = 0; i < paths.size(); ++i) {
          view::ViewPath v;
          v.label = labels ? (*labels)[i] : "path " + std::to_string(i + 1);
          for (const auto& q : pathFrom(paths[i])) v.waypoints.emplace_back(q);
          drawn.push_back(std::move(v));
        }
        std::vector<std::string> warnings;
        view::writeViewPage(out, view::viewData(t.task, t.context, static_cast<std::size_t>(k),
                                                drawn, {}, &warnings));
        return warnings;
      },
      py::arg("task"), py::arg("query"), py::arg("paths"), py::arg("out"),
      py::arg("labels") = py::none(),
      "Writes the 3D page of the query (as `multigoal view`): its scene, the arm, its goal set "
      "and the paths (each an N x 6 array), animated. Returns the warnings (a path that does "
      "not start at the query's start), also shown on the page.");
}

}  // namespace multigoal::python
