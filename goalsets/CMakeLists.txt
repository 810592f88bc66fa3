multigoal_add_library(goalsets
  SOURCES src/joint_limits.cpp src/equivalent_configurations.cpp src/goal_region.cpp
          src/goal_set.cpp
  PUBLIC_DEPS multigoal::kinematics)
