add_library(evonav_controllers kind.cpp builtin_kinds.cpp cpnc.cpp ffnc.cpp wall_follow.cpp elman.cpp bug.cpp ctrnn.cpp)
target_include_directories(evonav_controllers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/evonav>)
target_link_libraries(evonav_controllers PUBLIC evonav_io Eigen3::Eigen)
