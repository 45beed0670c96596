add_library(evonav_evolution genome.cpp genome_file.cpp config_file.cpp checkpoint.cpp initialise.cpp inspect.cpp nsga2.cpp config.cpp evaluate.cpp procedure.cpp run.cpp run_checks.cpp training.cpp epochs.cpp validation.cpp run_files.cpp summary.cpp fresh.cpp prefetch.cpp curriculum.cpp search/search.cpp search/openai_es.cpp search/cmaes.cpp search/xnes.cpp search/linalg.cpp search/novelty.cpp search/map_elites.cpp search/search_step.cpp)
target_include_directories(evonav_evolution PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_evolution PUBLIC evonav_io evonav_engine evonav_controllers evonav_mazes TBB::tbb
                                       PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
add_subdirectory(study)
