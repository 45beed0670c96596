add_library(evonav_engine raycast.cpp objectives.cpp objective_f2_geodesic.cpp objective_progress.cpp objective_reach.cpp robot.cpp world.cpp targets.cpp sensors.cpp episode.cpp readings_file.cpp)
target_include_directories(evonav_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_engine PUBLIC evonav_io evonav_mazes evonav_controllers PRIVATE box2d::box2d fmt::fmt nlohmann_json::nlohmann_json)
# GCC 12 vectorises pairs of scalar operations at -O2 (SLP): here that packs a point's x and y, just stored one by
# one, into one 16-byte load, and the failed store forwarding stalls the step (BM_ControlStep 663 -> 539 ns without
# it). The arithmetic is the same either way, so the results do not change.
target_compile_options(evonav_engine PRIVATE -fno-tree-slp-vectorize)
