# libFuzzer targets, one per file reader (clang only: cmake -DCMAKE_CXX_COMPILER=clang++
# -DMULTIGOAL_FUZZ=ON; scripts/fuzz builds and runs them). Each has a seed corpus from the
# repository's data in fuzz/corpus/READER.
set(MULTIGOAL_FUZZ_READERS task scene_yaml moveit_scene moveit_scene_yaml motion_plan_request robot
    robot_geometry tool profile path_csv runs_csv)
foreach(reader ${MULTIGOAL_FUZZ_READERS})
  set(extension ".yaml")
  if(reader STREQUAL "moveit_scene")
    set(extension ".scene")
  elseif(reader MATCHES "_csv$")
    set(extension ".csv")
  endif()
  add_executable(fuzz_${reader} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE MULTIGOAL_FUZZ_READER="${reader}"
                             MULTIGOAL_FUZZ_EXTENSION="${extension}")
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${reader} PRIVATE multigoal::tasks multigoal::comparison
                        multigoal::trajectory)
endforeach()
