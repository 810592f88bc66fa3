cmake_minimum_required(VERSION 3.17)  # CMP0099: a static library's link options reach the program
project(multigoal_goalsets_consumer LANGUAGES CXX)
# The goal-set library alone: its package needs Eigen and yaml-cpp, not the planners' (the test
# configures this with every other dependency disabled). COMPONENT names one to ask for. The
# program reaches multigoal only through a static library of its own, which links it privately.
set(COMPONENT goalsets CACHE STRING "The component asked for")
find_package(multigoal 0.1 REQUIRED COMPONENTS ${COMPONENT})
add_library(goal_counts STATIC goal_counts.cpp)
target_link_libraries(goal_counts PRIVATE multigoal::goalsets)
add_executable(goalsets_consumer main.cpp)
target_link_libraries(goalsets_consumer PRIVATE goal_counts)
