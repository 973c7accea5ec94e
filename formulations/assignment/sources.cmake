list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  assignment/assignment.cpp
  assignment/assignment_geodesics.cpp
  assignment/assignment_problem.cpp
  assignment/objective.cpp)
