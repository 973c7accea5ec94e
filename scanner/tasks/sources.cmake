list(APPEND OMTSCAN_SCANNER_SOURCES
  tasks/frontier_task_source.cpp
  tasks/importance.cpp
  tasks/known_scene_task_source.cpp
  tasks/oracle_task_source.cpp
  tasks/register_task_sources.cpp
  tasks/termination.cpp
  tasks/view_search.cpp
  tasks/views_task_source.cpp)
