add_executable(evonav main.cpp cli_common.cpp cmd_sense.cpp cmd_drive.cpp cmd_genome_random.cpp cmd_genome_eval.cpp
                      cmd_genome_inspect.cpp cmd_evolve.cpp cmd_config_defaults.cpp cmd_config_algorithms.cpp cmd_render.cpp cmd_maze_render.cpp cmd_maze_check.cpp
                      cmd_maze_generate.cpp cmd_maze_set.cpp cmd_compare.cpp cmd_view.cpp
                      cmd_experiment.cpp experiment_common.cpp cmd_test.cpp cmd_imitate.cpp noise_options.cpp test_charts.cpp cmd_study.cpp renderer.cpp mpi.cpp)
target_include_directories(evonav PRIVATE ${PROJECT_SOURCE_DIR})

target_link_libraries(evonav PRIVATE evonav_study evonav_evolution evonav_charts evonav_engine evonav_mazes CLI11::CLI11 TBB::tbb fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The renderer is opened at run time (tools/renderer.cpp), not linked: build it with evonav and find it by run path.
add_dependencies(evonav evonav_render)
# evonav_render (a shared library) reads the drawing types through the render headers only.
target_include_directories(evonav PRIVATE $<TARGET_PROPERTY:evonav_render,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(evonav PROPERTIES BUILD_RPATH "$<TARGET_FILE_DIR:evonav_render>")
# The MPI part is opened under mpirun only (tools/mpi.cpp), not linked either.
if(TARGET evonav_mpi)
  add_dependencies(evonav evonav_mpi)
endif()

if(EVONAV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
