find_package(benchmark REQUIRED)
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE multigoal::goalsets benchmark::benchmark
                      multigoal_warnings)

add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE multigoal::tasks benchmark::benchmark
                      multigoal_warnings)

add_executable(bench_trajectory bench_trajectory.cpp)
target_link_libraries(bench_trajectory PRIVATE multigoal::trajectory benchmark::benchmark
                      multigoal_warnings)

# Not a Google Benchmark: a program whose tables go into the README.
add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE multigoal::planners multigoal::tasks
                      multigoal_warnings)

add_executable(bench_optimiser bench_optimiser.cpp)
target_link_libraries(bench_optimiser PRIVATE multigoal::planners multigoal::tasks
                      multigoal_warnings)

# Not a Google Benchmark: RRTConnect*+S's anytime behaviour on goal sets, with its counters.
add_executable(bench_convergence bench_convergence.cpp)
target_link_libraries(bench_convergence PRIVATE multigoal::planners multigoal::tasks
                      multigoal_warnings)
