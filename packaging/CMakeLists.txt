# Installation layout and the Debian package (cpack -G DEB in the build tree).
include(GNUInstallDirs)
install(TARGETS seeker seeker-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
file(GLOB SEEKER_SHIPPED_SCENARIOS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
install(FILES ${SEEKER_SHIPPED_SCENARIOS} DESTINATION ${CMAKE_INSTALL_DATADIR}/seeker/scenarios)
# The shipped generalist policy and the user guide (Help > User Guide), found by core/install_paths.h.
install(FILES ${PROJECT_SOURCE_DIR}/resources/policies/generalist.policy DESTINATION ${CMAKE_INSTALL_DATADIR}/seeker/policies OPTIONAL)
install(FILES ${PROJECT_SOURCE_DIR}/resources/policies/planner-choice.json DESTINATION ${CMAKE_INSTALL_DATADIR}/seeker/policies)
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md DESTINATION ${CMAKE_INSTALL_DATADIR}/seeker/docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/img DESTINATION ${CMAKE_INSTALL_DATADIR}/seeker/docs)
install(FILES seeker.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(io.github.seeker.Seeker.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/io.github.seeker.Seeker.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/io.github.seeker.Seeker.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/seeker.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 48 128 256)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/seeker-${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps RENAME seeker.png)
endforeach()

set(CPACK_PACKAGE_NAME seeker)
set(CPACK_PACKAGE_VENDOR "Seeker")
set(CPACK_PACKAGE_CONTACT "Seeker developers <seeker@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "UAV search mission planner: DDPG agent and Dijkstra benchmark")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the libraries the binaries link
# LibTorch loads OpenBLAS at run time; without the OpenMP build it is about 8x slower.
# The Python module (import seeker) needs the Python it was built for (its ABI) and NumPy.
if(SEEKER_BUILD_PYTHON)
  math(EXPR SEEKER_PYTHON_NEXT_MINOR "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libopenblas0-openmp, python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~), python3 (<< ${Python_VERSION_MAJOR}.${SEEKER_PYTHON_NEXT_MINOR}), python3-numpy")
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libopenblas0-openmp")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
