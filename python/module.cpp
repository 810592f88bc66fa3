// The Python module `multigoal`: the library's own functions on numpy arrays, no second
// implementation of anything. Tasks come from their files or are built here from a robot, a
// tool, a joint-limit profile, a scene (from a file or from Python) and goal poses; every run
// goes through planners::plan, as the `plan` command's do. Errors are the library's, raised as
// ValueError (bad input: DataError, InvalidArgument) or RuntimeError (anything else) with the
// same one-line text the command line prints.
//
// One file an area: arguments.h (the checks and conversions), loaded_task.h (what a Task
// holds, built or loaded) and the bind_*.cpp files (bindings.h) that define the module's
// functions and classes, called here.
#include <pybind11/pybind11.h>

#include <ompl/util/Console.h>

#include <exception>

#include "arguments.h"
#include "bindings.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/version.h"

PYBIND11_MODULE(multigoal, m) {
  using namespace multigoal;
  using namespace multigoal::python;
  m.doc() =
      "multigoal: motion planning for UR arms to a goal set (every IK solution and its "
      "equivalent configurations), with the sampling planners, the goal-set optimiser and the "
      "hybrid of the C++ library.";

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL's progress chatter off, as the CLI's

  // Bad input, in the library's words, as ValueError; everything else is RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DataError& e) {
      raise(PyExc_ValueError, e.what());
    } catch (const InvalidArgument& e) {
      raise(PyExc_ValueError, e.what());
    }
  });

  m.attr("__version__") = version();
  m.def("data_directory", &dataDirectory,
        "The data directory the module reads (robots, profiles, tasks): $MULTIGOAL_DATA_DIR, "
        "else the one of the prefix the module is installed in, else the source tree's data/.");

  // Scene and Task before the functions that take them, so that their signatures name the
  // classes.
  bindKinematics(m);
  bindScene(m);
  bindTask(m);
  bindPlanning(m);
  bindView(m);
  bindTrajectory(m);
}
