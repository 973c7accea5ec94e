list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  coverage/set_cover.cpp)
