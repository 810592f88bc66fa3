find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)  # summary.json

add_library(multigoal_cli_commands STATIC arguments.cpp command_ik.cpp command_goals.cpp
            command_task.cpp command_time.cpp command_plan.cpp command_optimise.cpp
            command_compare.cpp command_view.cpp)
target_include_directories(multigoal_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(multigoal_cli_commands PUBLIC multigoal::tasks multigoal::trajectory multigoal::planners multigoal::comparison multigoal::view CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE multigoal_warnings)

add_executable(multigoal main.cpp)
target_link_libraries(multigoal PRIVATE multigoal_cli_commands multigoal_warnings)
install(TARGETS multigoal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
