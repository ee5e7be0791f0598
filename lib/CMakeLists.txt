add_library(stn_core STATIC
  stn/error.cpp
  stn/ticks.cpp
  stn/network.cpp
  stn/distance_graph.cpp
  stn/input.cpp
  stn/huge_pages.cpp
  stn/json_cursor.cpp
  stn/json_network.cpp
  stn/json_reader.cpp
  stn/dimacs_reader.cpp
  stn/reader.cpp
  stn/consistency.cpp
  stn/dijkstra.cpp
  stn/apsp.cpp
  stn/rigid.cpp
  stn/minimize.cpp
  stn/result_network.cpp
  stn/generate.cpp
  stn/schedule.cpp
  stn/dispatch.cpp
  stn/executive.cpp
  stn/drawing.cpp
  stn/dot_writer.cpp
  stn/json_tree.cpp
  stn/plan.cpp
  stn/rmpl.cpp
  stn/json_writer.cpp
  stn/dimacs_writer.cpp
  stn/output.cpp
)
target_include_directories(stn_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stn_core PUBLIC stn_options Threads::Threads PRIVATE nlohmann_json::nlohmann_json PkgConfig::CGRAPH)
