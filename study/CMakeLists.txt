add_library(evonav_study experiment.cpp presets.cpp study_tables.cpp analysis.cpp set_tests.cpp study.cpp figure_plan.cpp report.cpp
                         run_units.cpp compare.cpp viewer.cpp episode_views.cpp imitate.cpp imitation.cpp imitation_adam.cpp mpi/mpi_scheduler.cpp mpi/wire.cpp)
target_include_directories(evonav_study PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_study PUBLIC evonav_trials evonav_evolution evonav_io TBB::tbb
                                   PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# The MPI part: a shared library the command line opens only under mpirun (mpi/mpi_plugin.hpp).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(evonav_mpi SHARED mpi/mpi_plugin.cpp)
  target_include_directories(evonav_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(evonav_mpi PRIVATE MPI::MPI_CXX)
else()
  message(STATUS "MPI not found: evonav runs on one machine only (apt-get install libopenmpi-dev openmpi-bin)")
endif()
