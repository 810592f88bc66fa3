# Above both families: what joins them (the optimiser as an OMPL planner).
multigoal_add_library(planners
  SOURCES src/optimiser_planner.cpp
  PUBLIC_DEPS multigoal::sampling multigoal::optimisation)
