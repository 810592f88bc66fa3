multigoal_add_library(core
  SOURCES src/data_paths.cpp src/yaml_reader.cpp src/number_parsing.cpp src/atomic_file.cpp
    src/directory_lock.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
target_compile_definitions(multigoal_core PRIVATE
  MULTIGOAL_SOURCE_DATA_DIR="${MULTIGOAL_SOURCE_DATA_DIR}"
  MULTIGOAL_INSTALL_DATA_DIR="${MULTIGOAL_INSTALL_DATA_DIR}")
