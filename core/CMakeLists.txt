multigoal_add_library(core
  SOURCES src/data_paths.cpp src/yaml_reader.cpp src/number_parsing.cpp src/atomic_file.cpp
    src/directory_lock.cpp src/version.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp ${CMAKE_DL_LIBS})  # dladdr: where the running code was loaded from
target_compile_definitions(multigoal_core PRIVATE
  MULTIGOAL_VERSION="${PROJECT_VERSION}"
  MULTIGOAL_SOURCE_DATA_DIR="${MULTIGOAL_SOURCE_DATA_DIR}"
  MULTIGOAL_INSTALL_DATA_DIR="${MULTIGOAL_INSTALL_DATA_DIR}"
  MULTIGOAL_BUILD_DIR="${PROJECT_BINARY_DIR}"
  # An installed program finds its data relative to itself: PREFIX/bin/multigoal and
  # PREFIX/lib/pythonX.Y/dist-packages/multigoal*.so beside PREFIX/share/multigoal.
  MULTIGOAL_INSTALL_DATA_SUBDIR="${MULTIGOAL_INSTALL_DATA_SUBDIR}"
  MULTIGOAL_INSTALL_BIN_SUBDIR="${CMAKE_INSTALL_BINDIR}"
  MULTIGOAL_INSTALL_PYTHON_SUBDIR="${MULTIGOAL_PYTHON_SITE}"
  # `pip install .` (setup.py): PREFIX/lib/pythonX.Y/site-packages, the data in PREFIX/share.
  MULTIGOAL_PIP_PYTHON_SUBDIR="${MULTIGOAL_PIP_PYTHON_SITE}")
