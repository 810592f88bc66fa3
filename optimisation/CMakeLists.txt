find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
multigoal_add_library(optimisation
  SOURCES src/trajectory_problem.cpp src/ipopt_backend.cpp src/nlopt_backend.cpp
          src/ceres_backend.cpp src/goal_set_optimiser.cpp
  PUBLIC_DEPS multigoal::collision multigoal::goalsets
  PRIVATE_DEPS PkgConfig::IPOPT NLopt::nlopt Ceres::ceres)
