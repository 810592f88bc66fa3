find_package(OpenSSL REQUIRED)  # SHA-256 of the task digest
multigoal_add_library(tasks
  SOURCES src/task.cpp src/task_writer.cpp src/cubicle_task.cpp src/vine_task.cpp
          src/moveit_request.cpp src/task_digest.cpp
  PUBLIC_DEPS multigoal::collision multigoal::goalsets
  PRIVATE_DEPS OpenSSL::Crypto)
