# Above both families: what joins them (the registry of every planner's name, the optimiser
# as an OMPL planner, the hybrid of the two).
multigoal_add_library(planners
  SOURCES src/budget.cpp src/query.cpp src/optimiser_planner.cpp src/hybrid_planner.cpp
          src/registry.cpp src/plan.cpp
  PUBLIC_DEPS multigoal::sampling multigoal::optimisation multigoal::tasks)
