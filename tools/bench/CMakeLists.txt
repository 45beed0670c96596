add_executable(bench_engine bench_engine.cpp)
target_include_directories(bench_engine PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_engine PRIVATE evonav_engine benchmark::benchmark)
target_compile_definitions(bench_engine PRIVATE EVONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
