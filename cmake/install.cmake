# `cmake --install BUILD --prefix P`: the libraries with their CMake package (P/lib/cmake/evonav) and pkg-config file
# (P/lib/pkgconfig/evonav.pc), the public headers (P/include/evonav/LAYER/*.hpp, included as "LAYER/name.hpp"), the
# command line and its plug-ins (P/bin, P/lib), the Python package (P/lib/python3/dist-packages/evonav), the bundled
# mazes (P/share/evonav/mazes) and the docs (P/share/doc/evonav). The installed programs find their plug-ins and data
# relative to their own location, so the prefix can move. `cpack -G DEB` in BUILD makes a .deb of the same files.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(EVONAV_EXPORTED evonav_io evonav_mazes evonav_controllers evonav_engine evonav_evolution evonav_trials evonav_study)
foreach(t ${EVONAV_EXPORTED})
  string(REPLACE "evonav_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  add_library(evonav::${short} ALIAS ${t})
endforeach()
install(TARGETS ${EVONAV_EXPORTED} EXPORT evonavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(EXPORT evonavTargets NAMESPACE evonav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav COMPONENT dev)
configure_package_config_file(cmake/evonavConfig.cmake.in ${PROJECT_BINARY_DIR}/evonavConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/evonavConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/evonavConfig.cmake ${PROJECT_BINARY_DIR}/evonavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav COMPONENT dev)
configure_file(cmake/evonav.pc.in ${PROJECT_BINARY_DIR}/evonav.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/evonav.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The headers of every layer (the renderer's too, for the drawing types), but the engine's Box2D ray casts, which are
# internal to it, and the mazes' tangent graph, internal to check_maze: no installed header includes Box2D or oneTBB.
foreach(layer io mazes controllers engine evolution trials study render)
  install(DIRECTORY ${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evonav/${layer} COMPONENT dev
          FILES_MATCHING PATTERN "*.hpp" PATTERN "raycast.hpp" EXCLUDE
          PATTERN "tangent_graph.hpp" EXCLUDE)
endforeach()

# The command line finds libevonav_render.so and libevonav_mpi.so through its run path.
set_target_properties(evonav PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS evonav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS evonav_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime)
if(TARGET evonav_mpi)
  install(TARGETS evonav_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT mpi)
endif()
if(TARGET evonav_python)
  install(TARGETS evonav_python LIBRARY DESTINATION lib/python3/dist-packages/evonav COMPONENT python)
  install(FILES python/package/__init__.py DESTINATION lib/python3/dist-packages/evonav COMPONENT python)
endif()
install(DIRECTORY mazes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/evonav/mazes COMPONENT runtime
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(FILES README.md LICENSE CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The build tree keeps the installed layout for data: BUILD/share/evonav/mazes is the source's mazes folder, so one
# lookup (beside the binary: ../share/evonav) serves both.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/evonav)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/mazes ${PROJECT_BINARY_DIR}/share/evonav/mazes SYMBOLIC)

# cpack -G DEB: four packages, split as Debian splits a library (docs/embedding.md):
#  - evonav: the command line, its renderer plug-in, the mazes and the docs; its Depends are the shared libraries
#    that dpkg-shlibdeps finds (no -dev package, no MPI);
#  - evonav-mpi: the MPI plug-in, which brings the Open MPI runtime;
#  - evonav-dev: the static libraries, headers, CMake and pkg-config files, with the -dev packages find_package needs;
#  - python3-evonav: the Python package, for the Python version it was built against.
set(CPACK_PACKAGE_NAME evonav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "evonav developers <evonav@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "evolutionary-robotics simulator and experiment tool (CPNC, FFNC, NSGA-II, Box2D)")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME evonav)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "ffmpeg, gnuplot-nox")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "evonav-mpi, python3-evonav")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME evonav-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# What find_package(evonav) needs beside the static libraries, and the data its evonav_DATA_DIR names.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "evonav (= ${PROJECT_VERSION}), libbox2d-dev (>= 2.4), libeigen3-dev, nlohmann-json3-dev, libfmt-dev, libtbb-dev")
if(TARGET evonav_mpi)
  list(APPEND CPACK_COMPONENTS_ALL mpi)
  set(CPACK_DEBIAN_MPI_PACKAGE_NAME evonav-mpi)
  set(CPACK_DEBIAN_MPI_PACKAGE_DEPENDS "evonav (= ${PROJECT_VERSION}), openmpi-bin")
endif()
if(TARGET evonav_python)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-evonav)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  # The module is built for one CPython ABI (its file name says cpython-XY): the interpreter of that version only.
  math(EXPR evonav_py_next "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~), python3 (<< ${Python_VERSION_MAJOR}.${evonav_py_next}), python3-numpy, evonav (= ${PROJECT_VERSION})")
endif()
include(CPack)
