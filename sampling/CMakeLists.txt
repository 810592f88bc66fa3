find_package(ompl REQUIRED)
multigoal_add_library(sampling
  SOURCES src/ompl_adapters.cpp src/rrt_connect_star.cpp src/restarting_rrt_connect.cpp
          src/planner_factory.cpp src/paths_to_goals.cpp
  PUBLIC_DEPS multigoal::collision multigoal::goalsets ${OMPL_LIBRARIES})
# OMPL 1.5's headers trip -Wpedantic: include them as system headers.
target_include_directories(multigoal_sampling SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
# nanoflann (header only): the planner's nearest-neighbour k-d tree, private to its sources.
find_path(MULTIGOAL_NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NOT MULTIGOAL_NANOFLANN_INCLUDE_DIR)
  message(FATAL_ERROR "nanoflann.hpp not found: install libnanoflann-dev (scripts/setup-deps)")
endif()
target_include_directories(multigoal_sampling SYSTEM PRIVATE ${MULTIGOAL_NANOFLANN_INCLUDE_DIR})
