# The Python module `evonav` (pybind11, Debian packages only). Built against Debian's interpreter /usr/bin/python3
# (another python3 may come first on PATH without numpy); import it with PYTHONPATH=BUILD/python.
pybind11_add_module(evonav_python module.cpp convert.cpp maze_env.cpp maze_tools.cpp outside.cpp search.cpp imitate.cpp)
set_target_properties(evonav_python PROPERTIES OUTPUT_NAME evonav LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(evonav_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(evonav_python PRIVATE evonav_study evonav_evolution evonav_engine evonav_mazes evonav_io TBB::tbb fmt::fmt
                                            nlohmann_json::nlohmann_json)
