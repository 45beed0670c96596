add_library(evonav_mazes maze.cpp geometry.cpp cspace.cpp tangent_graph.cpp tangent_graph_shapes.cpp distance_field.cpp generate.cpp families.cpp maze_set.cpp maze_list.cpp maze_cache.cpp)
target_include_directories(evonav_mazes PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_mazes PUBLIC evonav_io nlohmann_json::nlohmann_json PRIVATE fmt::fmt TBB::tbb)
