cmake_minimum_required(VERSION 3.17)  # CMP0099, as a user of the data hook needs
project(multigoal_consumer LANGUAGES CXX)
find_package(multigoal 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE multigoal::planners)
