cmake_minimum_required(VERSION 3.16)
project(multigoal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Planning robot-arm motions to a goal set of equivalent configurations")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(MULTIGOAL_WERROR "Treat compiler warnings as errors" OFF)
# AddressSanitizer + UndefinedBehaviorSanitizer over every target (scripts/test-sanitizers):
# any report aborts the process.
option(MULTIGOAL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
set(MULTIGOAL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fsanitize-address-use-after-return=runtime -fno-omit-frame-pointer)
if(MULTIGOAL_SANITIZE)
  add_compile_options(${MULTIGOAL_SANITIZE_FLAGS})
  add_link_options(${MULTIGOAL_SANITIZE_FLAGS})
endif()
# libFuzzer targets for the file readers (clang; scripts/fuzz): every library is built with the
# fuzzer's coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer.
option(MULTIGOAL_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(MULTIGOAL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
option(MULTIGOAL_BUILD_TESTS "Build the test suite" ON)
option(MULTIGOAL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Not with the sanitizers or the fuzzers: an instrumented module cannot be loaded by an
# uninstrumented python3.
option(MULTIGOAL_BUILD_PYTHON "Build the Python module (python/)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Where the robot, profile and task data live: the source tree while building, the install
# prefix once installed (found from the installed program's own place, so that the prefix can be
# moved; core/include/multigoal/core/data_paths.h). MULTIGOAL_DATA_DIR overrides both at run time.
set(MULTIGOAL_SOURCE_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
set(MULTIGOAL_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/multigoal")
set(MULTIGOAL_INSTALL_DATA_SUBDIR "${CMAKE_INSTALL_DATADIR}/multigoal")  # under the prefix

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(multigoal_warnings INTERFACE)
target_compile_options(multigoal_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
                       -Wconversion -Wsign-conversion -Wdouble-promotion)
if(MULTIGOAL_WERROR)
  target_compile_options(multigoal_warnings INTERFACE -Werror)
endif()

# multigoal_add_library(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# One static library per folder, exported as multigoal::<name>.
function(multigoal_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(multigoal_${name} ${ARG_SOURCES})
  add_library(multigoal::${name} ALIAS multigoal_${name})
  set_target_properties(multigoal_${name} PROPERTIES EXPORT_NAME ${name}
                        OUTPUT_NAME multigoal_${name})
  target_include_directories(multigoal_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(multigoal_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:multigoal_warnings>)
  # The headers use C++17 (std::optional, ...): consumers get it from the exported target, not
  # from their compiler's default (clang 14's is C++14).
  target_compile_features(multigoal_${name} PUBLIC cxx_std_17)
  install(TARGETS multigoal_${name} EXPORT multigoalTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# Before the libraries: core/ needs to know where the module is installed.
set(MULTIGOAL_PYTHON OFF)
if(MULTIGOAL_BUILD_PYTHON AND NOT MULTIGOAL_SANITIZE AND NOT MULTIGOAL_FUZZ)
  # Here, not in python/: the tests run the interpreter found. Debian's, which has the numpy
  # and pytest that scripts/setup-deps installs, unless one is named (-DPython3_EXECUTABLE=):
  # not whatever pyenv or venv shim comes first on PATH.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  set(MULTIGOAL_PYTHON_SITE
      lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
      CACHE STRING "Where `cmake --install` puts the Python module, under the prefix")
  set(MULTIGOAL_PIP_PYTHON_SITE
      lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  set(MULTIGOAL_PYTHON ON)
endif()

add_subdirectory(core)
add_subdirectory(kinematics)
add_subdirectory(goalsets)
add_subdirectory(trajectory)
add_subdirectory(collision)
add_subdirectory(tasks)
add_subdirectory(optimisation)
add_subdirectory(sampling)
add_subdirectory(planners)
add_subdirectory(view)
add_subdirectory(comparison)
add_subdirectory(cli)
if(MULTIGOAL_PYTHON)
  add_subdirectory(python)
endif()
if(MULTIGOAL_FUZZ)
  add_subdirectory(fuzz)
endif()

install(DIRECTORY data/ DESTINATION ${MULTIGOAL_INSTALL_DATA_SUBDIR})
install(EXPORT multigoalTargets NAMESPACE multigoal::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multigoal)
configure_package_config_file(cmake/multigoalConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/multigoalConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multigoal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/multigoalConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/multigoalConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/multigoalConfigVersion.cmake
              cmake/multigoal_installed_data_dir.cpp.in
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multigoal)

if(MULTIGOAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MULTIGOAL_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
