add_library(evonav_study statistics.cpp experiment.cpp trials.cpp analysis.cpp study.cpp figure_plan.cpp report.cpp)
target_include_directories(evonav_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evonav_study PUBLIC evonav_evolution evonav_io TBB::tbb
                                   PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
