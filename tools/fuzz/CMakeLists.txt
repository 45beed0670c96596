# libFuzzer targets (clang only): cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DEVONAV_FUZZ=ON
foreach(target maze genome config checkpoint csv)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE evonav_evolution nlohmann_json::nlohmann_json)
  target_compile_definitions(fuzz_${target} PRIVATE EVONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
