# The peer programs of scripts/bench, built apart from stn (they need Boost and LEMON).
cmake_minimum_required(VERSION 3.20)
project(stn_bench_peers LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(Boost REQUIRED)
foreach(peer boost_bellman_ford boost_bellman_ford_strong boost_johnson lemon_bellman_ford)
  add_executable(${peer} ${peer}.cpp)
  target_link_libraries(${peer} PRIVATE Boost::boost)
endforeach()
target_link_libraries(lemon_bellman_ford PRIVATE lemon)
# The round trip of one observed event through `stn dispatch --observe -`.
add_executable(observe_latency observe_latency.cpp)
# LEMON 1.3 uses std::allocator members that C++20 removed.
set_target_properties(lemon_bellman_ford PROPERTIES CXX_STANDARD 17)
