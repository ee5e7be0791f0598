find_package(doctest REQUIRED)

add_executable(stn_tests
  main.cpp
  oracle.cpp
  test_ticks.cpp
  test_network.cpp
  test_distance_graph.cpp
  test_json_reader.cpp
  test_dimacs_reader.cpp
  test_consistency.cpp
  test_writers.cpp
  test_apsp.cpp
  test_dijkstra.cpp
  test_rigid.cpp
  test_minimize.cpp
  test_schedule.cpp
  test_dispatcher.cpp
  test_executive.cpp
  test_observations.cpp
  test_tick_scale.cpp
  test_reader.cpp
  test_constraint_source.cpp
  test_foreign.cpp
  test_explain.cpp
  test_text_table.cpp
  test_input.cpp
  test_output.cpp
  test_pair_naming.cpp
  test_json_tree.cpp
  test_suggest.cpp
  test_dot_writer.cpp
  test_plan.cpp
  test_rmpl.cpp
  test_generate.cpp
)
target_compile_definitions(stn_tests PRIVATE STN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(stn_tests PRIVATE stn_core stn_options doctest::doctest PkgConfig::CGRAPH)
add_test(NAME unit COMMAND stn_tests)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run.py $<TARGET_FILE:stn>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
