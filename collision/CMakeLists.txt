find_package(fcl REQUIRED)
find_package(hwy REQUIRED)
multigoal_add_library(collision
  SOURCES src/shape.cpp src/scene.cpp src/moveit_scene.cpp src/moveit_scene_yaml.cpp src/robot_geometry.cpp
          src/collision_world.cpp src/distance_field.cpp src/sphere_cover.cpp
          src/sphere_checker.cpp src/sphere_kernel.cpp src/path_referee.cpp
          src/checked_trajectory.cpp
  PUBLIC_DEPS multigoal::kinematics multigoal::goalsets multigoal::trajectory
  PRIVATE_DEPS fcl hwy::hwy)
# The SIMD kernel includes itself once per instruction set (Highway's foreach_target).
target_include_directories(multigoal_collision PRIVATE src)
