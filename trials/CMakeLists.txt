add_library(evonav_trials statistics.cpp ood.cpp trials.cpp trial_genomes.cpp trial_tables.cpp trial_checks.cpp)
target_include_directories(evonav_trials PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_trials PUBLIC evonav_evolution evonav_io TBB::tbb
                                    PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
