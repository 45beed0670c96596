# evonav's FFNC navigation problem as a pagmo2 user-defined problem, evolved by pagmo's nsga2 and moead beside
# evonav's own NSGA-II (Debian: libpagmo-dev). Built against an installed evonav or, from evonav's own build, its
# targets:
#   cmake -S examples/pagmo -B pagmo-build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build pagmo-build
cmake_minimum_required(VERSION 3.25)
project(evonav_pagmo LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-ffp-contract=off -fno-fast-math)

find_package(evonav 0.2 CONFIG REQUIRED)
find_package(Pagmo REQUIRED)
add_executable(pagmo-evonav main.cpp)
target_link_libraries(pagmo-evonav PRIVATE evonav::evolution Pagmo::pagmo)
