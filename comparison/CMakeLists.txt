find_package(ompl REQUIRED)
find_package(Boost REQUIRED)
multigoal_add_library(comparison
  SOURCES src/spec.cpp src/rows.cpp src/runs_file.cpp src/run.cpp src/worker_pool.cpp
          src/progress.cpp src/sweep.cpp src/statistics.cpp src/figures.cpp src/report.cpp src/sweep_view.cpp
  PUBLIC_DEPS multigoal::tasks multigoal::planners multigoal::trajectory
  PRIVATE_DEPS Boost::boost multigoal::view)
target_include_directories(multigoal_comparison SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
