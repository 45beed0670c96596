# `cmake --install BUILD --prefix P`: the libraries with their CMake package (P/lib/cmake/evonav) and pkg-config file
# (P/lib/pkgconfig/evonav.pc), the public headers (P/include/evonav/LAYER/*.hpp, included as "LAYER/name.hpp"), the
# command line and its plug-ins (P/bin, P/lib), the Python package (P/lib/python3/dist-packages/evonav), the bundled
# mazes (P/share/evonav/mazes) and the docs (P/share/doc/evonav). The installed programs find their plug-ins and data
# relative to their own location, so the prefix can move. `cpack -G DEB` in BUILD makes a .deb of the same files.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(EVONAV_EXPORTED evonav_io evonav_mazes evonav_controllers evonav_engine evonav_evolution evonav_study)
foreach(t ${EVONAV_EXPORTED})
  string(REPLACE "evonav_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  add_library(evonav::${short} ALIAS ${t})
endforeach()
install(TARGETS ${EVONAV_EXPORTED} EXPORT evonavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT evonavTargets NAMESPACE evonav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav)
configure_package_config_file(cmake/evonavConfig.cmake.in ${PROJECT_BINARY_DIR}/evonavConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/evonavConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/evonavConfig.cmake ${PROJECT_BINARY_DIR}/evonavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/evonav)
configure_file(cmake/evonav.pc.in ${PROJECT_BINARY_DIR}/evonav.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/evonav.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The headers of every layer (the renderer's too, for the drawing types), but the engine's Box2D ray casts, which are
# internal to it: no installed header includes Box2D or oneTBB.
foreach(layer io mazes controllers engine evolution render)
  install(DIRECTORY ${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evonav/${layer} FILES_MATCHING PATTERN "*.hpp"
          PATTERN "study" EXCLUDE PATTERN "raycast.hpp" EXCLUDE)
endforeach()
install(DIRECTORY evolution/study/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/evonav/evolution/study
        FILES_MATCHING PATTERN "*.hpp")

# The command line finds libevonav_render.so and libevonav_mpi.so through its run path.
set_target_properties(evonav PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS evonav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS evonav_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET evonav_mpi)
  install(TARGETS evonav_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
if(TARGET evonav_python)
  install(TARGETS evonav_python LIBRARY DESTINATION lib/python3/dist-packages/evonav)
  install(FILES python/package/__init__.py DESTINATION lib/python3/dist-packages/evonav)
endif()
install(DIRECTORY mazes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/evonav/mazes FILES_MATCHING PATTERN "*.json")
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md LICENSE CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The build tree keeps the installed layout for data: BUILD/share/evonav/mazes is the source's mazes folder, so one
# lookup (beside the binary: ../share/evonav) serves both.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/evonav)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/mazes ${PROJECT_BINARY_DIR}/share/evonav/mazes SYMBOLIC)

# cpack -G DEB: one package, the command line, the libraries with their headers and CMake files, the Python package.
set(CPACK_PACKAGE_NAME evonav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "evonav developers <evonav@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "evolutionary-robotics simulator and experiment tool (CPNC, FFNC, NSGA-II, Box2D)")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Beside the shared libraries dpkg-shlibdeps finds: what find_package(evonav) and the Python package need.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libbox2d-dev (>= 2.4), libeigen3-dev, nlohmann-json3-dev, libfmt-dev, libtbb-dev, python3, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, gnuplot-nox, openmpi-bin")
include(CPack)
