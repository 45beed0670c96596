add_executable(evonav main.cpp cli_common.cpp cmd_sense.cpp cmd_drive.cpp cmd_genome_random.cpp cmd_genome_eval.cpp
                      cmd_genome_inspect.cpp cmd_evolve.cpp cmd_config_defaults.cpp cmd_render.cpp cmd_maze_render.cpp
                      cmd_experiment.cpp)
target_include_directories(evonav PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(evonav PRIVATE EVONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(evonav PRIVATE evonav_study evonav_evolution evonav_render evonav_engine evonav_mazes CLI11::CLI11 TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)

if(EVONAV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
