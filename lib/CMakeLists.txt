# The core library, one target per layer. Each layer sees its own headers and those of the
# layers it links, nothing else: an include that goes the wrong way does not compile.
#
#   base  <-  model  <-  io  <-  plan
#                    <-  algorithms  <-  draw
function(stn_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(stn_${name} STATIC ${LAYER_SOURCES})
  target_include_directories(stn_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_link_libraries(stn_${name} PUBLIC stn_options ${LAYER_LINKS} PRIVATE ${LAYER_PRIVATE_LINKS})
endfunction()

stn_layer(base
  SOURCES base/stn/error.cpp base/stn/ticks.cpp base/stn/input.cpp base/stn/output.cpp
          base/stn/huge_pages.cpp base/stn/text_table.cpp base/stn/suggest.cpp
  LINKS Threads::Threads)
stn_layer(model
  SOURCES model/stn/network.cpp model/stn/distance_graph.cpp model/stn/distance_matrix.cpp
          model/stn/pair_naming.cpp model/stn/tick_scale.cpp
  LINKS stn_base)
stn_layer(io
  SOURCES io/stn/json_cursor.cpp io/stn/json_network.cpp io/stn/json_reader.cpp
          io/stn/json_tree.cpp io/stn/dimacs_reader.cpp io/stn/reader.cpp io/stn/json_writer.cpp
          io/stn/dimacs_writer.cpp io/stn/apsp_writer.cpp io/stn/observations.cpp
          io/stn/constraint_source.cpp io/stn/foreign.cpp io/stn/plain_text.cpp
          io/stn/graphml.cpp io/stn/heatlab.cpp io/stn/tpn.cpp io/stn/xml.cpp io/stn/writer.cpp
  LINKS stn_model
  PRIVATE_LINKS nlohmann_json::nlohmann_json PkgConfig::PUGIXML)
stn_layer(algorithms
  SOURCES algorithms/stn/consistency.cpp algorithms/stn/dijkstra.cpp algorithms/stn/apsp.cpp
          algorithms/stn/rigid.cpp algorithms/stn/minimize.cpp algorithms/stn/schedule.cpp
          algorithms/stn/dispatcher.cpp algorithms/stn/executive.cpp algorithms/stn/generate.cpp
          algorithms/stn/explain.cpp
  LINKS stn_model)
stn_layer(plan
  SOURCES plan/stn/plan.cpp plan/stn/rmpl.cpp
  LINKS stn_io)
stn_layer(draw
  SOURCES draw/stn/drawing.cpp draw/stn/dot_writer.cpp
  LINKS stn_algorithms
  PRIVATE_LINKS PkgConfig::CGRAPH)

# Everything, for the binary, the tests and the fuzz targets.
add_library(stn_core INTERFACE)
target_link_libraries(stn_core INTERFACE stn_plan stn_draw)
