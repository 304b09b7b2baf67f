# Benchmarks of the DEM core, linked against the wmake-built libdemCore.so.
#   source etc/bashrc && ./Allwmake
#   cmake -S benchmarks -B build/benchmarks && cmake --build build/benchmarks
cmake_minimum_required(VERSION 3.16)
project(poroDEMBenchmarks LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/demCore.cmake)

# -O3 only: no -march=native, results must be reproducible on any x86-64
set(denseBed ${CMAKE_CURRENT_SOURCE_DIR}/denseBed/denseBedBenchmark.cpp)
if(EXISTS ${denseBed})
    add_executable(denseBedBenchmark ${denseBed})
    target_compile_options(denseBedBenchmark PRIVATE -Wall -Wextra -O3)
    target_link_libraries(denseBedBenchmark PRIVATE demCore)
endif()
