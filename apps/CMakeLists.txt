add_executable(stn
  stn/main.cpp
  stn/common.cpp
  stn/table.cpp
  stn/cmd_check.cpp
  stn/cmd_apsp.cpp
  stn/cmd_minimize.cpp
  stn/cmd_schedule.cpp
  stn/cmd_dispatch.cpp
  stn/cmd_dot.cpp
  stn/cmd_compile.cpp
  stn/cmd_convert.cpp
  stn/cmd_gen.cpp
)
target_include_directories(stn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(stn PRIVATE STN_VERSION="${PROJECT_VERSION}")
target_link_libraries(stn PRIVATE stn_core stn_options CLI11::CLI11)
