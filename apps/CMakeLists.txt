add_executable(stn
  cli/main.cpp
  cli/common.cpp
  cli/cmd_check.cpp
  cli/cmd_explain.cpp
  cli/cmd_apsp.cpp
  cli/cmd_minimize.cpp
  cli/cmd_schedule.cpp
  cli/cmd_dispatch.cpp
  cli/cmd_dot.cpp
  cli/cmd_compile.cpp
  cli/cmd_convert.cpp
  cli/cmd_gen.cpp
)
target_include_directories(stn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(stn PRIVATE STN_VERSION="${PROJECT_VERSION}")
target_link_libraries(stn PRIVATE stn_core stn_options CLI11::CLI11)
