find_package(fcl REQUIRED)
find_package(hwy REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
multigoal_add_library(collision
  SOURCES src/shape.cpp src/scene.cpp src/moveit_scene.cpp src/moveit_scene_yaml.cpp src/robot_geometry.cpp
          src/collision_world.cpp src/distance_field.cpp src/sphere_cover.cpp
          src/sphere_checker.cpp src/sphere_kernel.cpp src/path_referee.cpp
          src/checked_trajectory.cpp src/triangle_mesh.cpp src/urdf_fragment.cpp
  PUBLIC_DEPS multigoal::kinematics multigoal::goalsets multigoal::trajectory
  PRIVATE_DEPS fcl hwy::hwy urdfdom::urdfdom_model assimp::assimp)
# The SIMD kernel includes itself once per instruction set (Highway's foreach_target).
target_include_directories(multigoal_collision PRIVATE src)
