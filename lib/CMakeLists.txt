# The core library, one target per layer. Each layer sees its own headers and those of the
# layers it links, nothing else: an include that goes the wrong way does not compile.
#
#   base  <-  ticks  <-  model  <-  io  <-  plan
#                               <-  algorithms  <-  draw
#                         io, algorithms  <-  report
#
# Every layer from `ticks` up holds or computes ticks, and is built once per tick width
# (stn/tick_width.hpp): stn_model64 with int64 ticks, stn_model128 with 128-bit ticks, and so
# on. `base` knows no ticks and is built once.
# stn_layer(NAME [TICKED] SOURCES ... [LINKS ...] [TICKED_LINKS ...] [PRIVATE_LINKS ...]):
# TICKED_LINKS name other ticked layers without their width, linked in the same width.
function(stn_layer name)
  cmake_parse_arguments(LAYER "TICKED" "FOLDER" "SOURCES;LINKS;TICKED_LINKS;PRIVATE_LINKS"
                        ${ARGN})
  if(NOT LAYER_FOLDER)
    set(LAYER_FOLDER ${name})
  endif()
  set(widths none)
  if(LAYER_TICKED)
    set(widths ${STN_TICK_WIDTHS})
  endif()
  foreach(width IN LISTS widths)
    if(width STREQUAL "none")
      set(width "")
    endif()
    set(target stn_${name}${width})
    add_library(${target} STATIC ${LAYER_SOURCES})
    target_include_directories(${target} PUBLIC
                               $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${LAYER_FOLDER}>
                               $<INSTALL_INTERFACE:include>)
    set(ticked_links ${LAYER_TICKED_LINKS})
    list(TRANSFORM ticked_links PREPEND stn_)
    list(TRANSFORM ticked_links APPEND "${width}")
    # Our warnings are for our build only, not for a project that uses the installed library.
    target_link_libraries(${target} PUBLIC $<BUILD_INTERFACE:stn_options> ${LAYER_LINKS}
                          ${ticked_links} PRIVATE ${LAYER_PRIVATE_LINKS})
    if(width STREQUAL "128")
      target_compile_definitions(${target} PRIVATE STN_WIDE_TICKS)
    endif()
  endforeach()
endfunction()

stn_layer(base
  SOURCES base/stn/error.cpp base/stn/input.cpp base/stn/output.cpp
          base/stn/text_table.cpp base/stn/suggest.cpp base/stn/progress.cpp
          base/stn/prefault.cpp
  LINKS Threads::Threads)
stn_layer(ticks TICKED FOLDER base
  SOURCES base/stn/ticks.cpp
  LINKS stn_base)
stn_layer(model TICKED
  SOURCES model/stn/network.cpp model/stn/distance_graph.cpp model/stn/distance_matrix.cpp
          model/stn/pair_naming.cpp model/stn/tick_scale.cpp
  TICKED_LINKS ticks)
stn_layer(io TICKED
  SOURCES io/stn/json_cursor.cpp io/stn/json_network.cpp io/stn/json_handler.cpp
          io/stn/json_reader.cpp
          io/stn/json_tree.cpp io/stn/dimacs_reader.cpp io/stn/reader.cpp io/stn/json_writer.cpp
          io/stn/dimacs_writer.cpp io/stn/apsp_writer.cpp io/stn/observations.cpp
          io/stn/constraint_source.cpp io/stn/foreign.cpp io/stn/plain_text.cpp
          io/stn/graphml.cpp io/stn/heatlab.cpp io/stn/tpn.cpp io/stn/cctp.cpp io/stn/xml.cpp io/stn/writer.cpp
  TICKED_LINKS model
  PRIVATE_LINKS nlohmann_json::nlohmann_json ${STN_PUGIXML})
stn_layer(algorithms TICKED
  SOURCES algorithms/stn/consistency.cpp algorithms/stn/dijkstra.cpp
          algorithms/stn/monotone_queue.cpp algorithms/stn/apsp.cpp
          algorithms/stn/rigid.cpp algorithms/stn/minimize.cpp algorithms/stn/schedule.cpp
          algorithms/stn/dispatcher.cpp algorithms/stn/executive.cpp algorithms/stn/generate.cpp
          algorithms/stn/generate_stnu.cpp
          algorithms/stn/explain.cpp algorithms/stn/controllability.cpp
          algorithms/stn/morris2014.cpp algorithms/stn/rul.cpp
          algorithms/stn/semi_reducible.cpp algorithms/stn/strong_controllability.cpp
          algorithms/stn/stnu_execution.cpp
  TICKED_LINKS model)
stn_layer(plan TICKED
  SOURCES plan/stn/plan.cpp plan/stn/rmpl.cpp
  TICKED_LINKS io)
stn_layer(report TICKED
  SOURCES report/stn/report.cpp report/stn/controllability_report.cpp
          report/stn/dispatch_trace.cpp
  TICKED_LINKS io algorithms)
stn_layer(draw TICKED
  SOURCES draw/stn/drawing.cpp draw/stn/dot_writer.cpp
  TICKED_LINKS algorithms
  PRIVATE_LINKS ${STN_CGRAPH})

# Everything in one width, for the binary, the tests and the fuzz targets: stn_all64 and
# stn_all128. A target that links one compiles its own ticked sources in the same width
# (STN_WIDE_TICKS for 128).
foreach(width ${STN_TICK_WIDTHS})
  add_library(stn_all${width} INTERFACE)
  target_link_libraries(stn_all${width} INTERFACE stn_plan${width} stn_report${width}
                                                   stn_draw${width})
endforeach()

# The installed library: the int64 build of every layer, as the CMake package `stn` whose
# target stn::stn is everything (find_package(stn) then target_link_libraries(... stn::stn)),
# and the headers under include/stn/.
include(CMakePackageConfigHelpers)
set_target_properties(stn_all64 PROPERTIES EXPORT_NAME stn)
set(STN_INSTALLED stn_base stn_ticks64 stn_model64 stn_io64 stn_algorithms64 stn_plan64 stn_report64
                  stn_draw64
                  stn_all64)
if(STN_STATIC)
  list(APPEND STN_INSTALLED stn_cgraph)
endif()
install(TARGETS ${STN_INSTALLED} EXPORT stnTargets ARCHIVE DESTINATION lib)
foreach(folder base model io algorithms plan report draw)
  install(DIRECTORY ${folder}/stn/ DESTINATION include/stn FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT stnTargets NAMESPACE stn:: DESTINATION lib/cmake/stn)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stnConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/stnConfig.cmake
                              INSTALL_DESTINATION lib/cmake/stn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stnConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stnConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/stnConfigVersion.cmake DESTINATION lib/cmake/stn)
