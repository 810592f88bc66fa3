find_package(fcl REQUIRED)
multigoal_add_library(collision
  SOURCES src/shape.cpp src/scene.cpp src/moveit_scene.cpp src/robot_geometry.cpp
          src/collision_world.cpp src/distance_field.cpp
  PUBLIC_DEPS multigoal::kinematics multigoal::goalsets
  PRIVATE_DEPS fcl)
