# The command line, built once per tick width (stn/tick_width.hpp) and linked into one binary:
# main.cpp runs the int64 build, and the 128-bit one when an input needs it.
set(STN_CLI_SOURCES
  cli/app.cpp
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
foreach(width ${STN_TICK_WIDTHS})
  add_library(stn_cli${width} STATIC ${STN_CLI_SOURCES})
  target_include_directories(stn_cli${width} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(stn_cli${width} PRIVATE STN_VERSION="${PROJECT_VERSION}")
  target_link_libraries(stn_cli${width} PUBLIC stn_core${width} stn_options CLI11::CLI11)
  if(width STREQUAL "128")
    target_compile_definitions(stn_cli${width} PRIVATE STN_WIDE_TICKS)
  endif()
endforeach()

add_executable(stn cli/main.cpp)
target_link_libraries(stn PRIVATE stn_cli64 stn_cli128)
