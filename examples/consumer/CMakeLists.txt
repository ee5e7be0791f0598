# A program that uses the installed stn library: configure with
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
# where PREFIX is where `cmake --install build --prefix PREFIX` put stn.
cmake_minimum_required(VERSION 3.20)
project(stn_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(stn 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE stn::stn)
