find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# The drawing part (OSMesa, libpng, giflib) is a shared library, which the command line opens only when it draws
# (plugin.hpp); the gnuplot chart scripts need no OSMesa and stay a static library.
add_library(evonav_render SHARED canvas.cpp png.cpp figure.cpp gif.cpp animation.cpp plugin.cpp)
target_include_directories(evonav_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evonav_render PUBLIC evonav_io evonav_engine evonav_mazes PRIVATE PkgConfig::OSMESA PNG::PNG GIF::GIF fmt::fmt)
add_library(evonav_charts charts.cpp)
target_include_directories(evonav_charts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evonav_charts PUBLIC evonav_io PRIVATE fmt::fmt)
