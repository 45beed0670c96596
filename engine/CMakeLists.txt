add_library(evonav_engine robot.cpp world.cpp targets.cpp sensors.cpp episode.cpp)
target_include_directories(evonav_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evonav_engine PUBLIC evonav_io evonav_mazes evonav_controllers PRIVATE box2d::box2d fmt::fmt)
