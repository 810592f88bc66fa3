cmake_minimum_required(VERSION 3.17)  # CMP0099, as a user of the data hook needs
project(multigoal_consumer LANGUAGES CXX)
find_package(multigoal 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE multigoal::planners)
# The README's planning example as it is printed there (its first C++ block, the one that
# includes planners/plan.h), compiled against the package and run: the README cannot drift
# from the library. Its #include lines at file scope, the rest as main's body.
if(MULTIGOAL_README)
  file(READ ${MULTIGOAL_README} readme)
  string(FIND "${readme}" "```cpp\n#include \"multigoal/planners/plan.h\"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${MULTIGOAL_README}: no C++ block that includes multigoal/planners/plan.h")
  endif()
  string(SUBSTRING "${readme}" ${at} -1 rest)
  string(LENGTH "```cpp\n" open)
  string(SUBSTRING "${rest}" ${open} -1 rest)
  string(FIND "${rest}" "```" close)
  string(SUBSTRING "${rest}" 0 ${close} block)
  # Lines that begin with #include (a leading newline lets the first line match as the others).
  string(REGEX MATCHALL "\n#include[^\n]*" includes "\n${block}")
  string(REGEX REPLACE "\n#include[^\n]*" "" body "\n${block}")
  string(REPLACE ";" "" includes "${includes}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp
       "// Generated from ${MULTIGOAL_README}.${includes}\n#include <cstdio>\n\nint main() {${body}"
       "  std::printf(\"readme example: %s, %.3f rad\\n\", r.solved() ? \"solved\" : \"no path\", "
       "r.length);\n  return r.solved() ? 0 : 1;\n}\n")
  add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
  target_link_libraries(readme_example PRIVATE multigoal::planners)
endif()
