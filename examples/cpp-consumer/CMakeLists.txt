# A program of its own built against an installed evonav:
#   cmake -S examples/cpp-consumer -B consumer-build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build consumer-build
cmake_minimum_required(VERSION 3.25)
project(evonav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# The same floating point as evonav's own build (SPEC 8), so that episodes give the same numbers.
add_compile_options(-ffp-contract=off -fno-fast-math)

find_package(evonav 0.2 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE evonav::evolution)
