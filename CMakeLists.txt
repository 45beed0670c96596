cmake_minimum_required(VERSION 3.25)
project(evonav VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static layers also go into the Python module
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(EVONAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EVONAV_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(EVONAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EVONAV_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(EVONAV_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)

# SPEC 8: reproducible floating point (no fused multiply-add contraction, no fast-math).
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic)
if(EVONAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)

add_compile_definitions(EVONAV_VERSION="${PROJECT_VERSION}")
include(GNUInstallDirs)  # before the layers: their installed include folder is ${CMAKE_INSTALL_INCLUDEDIR}/evonav

add_subdirectory(io)
add_subdirectory(mazes)
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(evolution)
add_subdirectory(trials)
add_subdirectory(study)
add_subdirectory(render)
add_subdirectory(tools)

if(EVONAV_PYTHON)
  # Debian's interpreter, explicitly: a python3 first on PATH (pyenv, conda) may lack numpy and pybind11.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the evonav module")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: the Python module is not built (apt-get install pybind11-dev)")
    set(EVONAV_PYTHON OFF)
  endif()
endif()

if(EVONAV_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

if(EVONAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
