find_package(benchmark REQUIRED)
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE multigoal::goalsets benchmark::benchmark
                      multigoal_warnings)
