multigoal_add_library(kinematics
  SOURCES src/pose.cpp src/ur_model.cpp src/forward_kinematics.cpp src/inverse_kinematics.cpp
  PUBLIC_DEPS multigoal::core Eigen3::Eigen)
