multigoal_add_library(trajectory
  SOURCES src/path.cpp src/blended_path.cpp src/time_optimal.cpp src/path_csv.cpp
          src/joint_trajectory.cpp
  PUBLIC_DEPS multigoal::core Eigen3::Eigen
  PRIVATE_DEPS multigoal::kinematics)  # the one path-length metric (a header)
