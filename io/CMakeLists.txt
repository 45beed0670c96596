add_library(evonav_io json_fields.cpp random.cpp files.cpp number.cpp sha256.cpp lock.cpp csv.cpp lanes.cpp process.cpp)
target_include_directories(evonav_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_io PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
