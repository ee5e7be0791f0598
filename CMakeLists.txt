cmake_minimum_required(VERSION 3.20)
project(stn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STN_WERROR "Treat warnings as errors" OFF)

# Warnings and sanitizers travel with this interface target.
add_library(stn_options INTERFACE)
target_compile_options(stn_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12 reports `"literal" + std::string` as overlapping memcpy (GCC bug 105651, a false positive).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(stn_options INTERFACE -Wno-restrict)
endif()
if(STN_WERROR)
  target_compile_options(stn_options INTERFACE -Werror)
endif()
if(STN_SANITIZE)
  target_compile_options(stn_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(stn_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CGRAPH REQUIRED IMPORTED_TARGET libcgraph)

add_subdirectory(lib)
add_subdirectory(apps)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
