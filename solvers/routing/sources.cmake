list(APPEND OMTSCAN_SOLVERS_SOURCES
  routing/amtsp.cpp
  routing/christofides.cpp
  routing/dispatcher.cpp
  routing/genetic_mtsp.cpp
  routing/hungarian.cpp
  routing/local_route.cpp
  routing/min_weight_matching.cpp
  routing/nearest.cpp
  routing/register_dispatchers.cpp
  routing/register_sequencers.cpp
  routing/route_polish.cpp
  routing/sequencer.cpp
  routing/sequencer_base.cpp)
# LEMON 1.3's graph maps call std::allocator::construct/destroy, which C++20 removed; this one
# translation unit (it includes nothing else from the project) is therefore compiled as C++17.
set_source_files_properties(routing/min_weight_matching.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
