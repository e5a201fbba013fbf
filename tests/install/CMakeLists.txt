# The installed tree and the Debian package work without the source tree (README.md, "Install and
# package"). Both read the build tree, so they hold the lock the boundary probes hold.
add_test(NAME install_runs_without_source_tree
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix -DCXX=${CMAKE_CXX_COMPILER} -DCONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_runs_without_source_tree PROPERTIES RESOURCE_LOCK starfish_build_tree LABELS install)

add_test(NAME data_dir_lookup
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:starfish> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/data_dir_test.cmake)
set_tests_properties(data_dir_lookup PROPERTIES LABELS install)

find_program(STARFISH_DPKG_DEB dpkg-deb)
if(STARFISH_DPKG_DEB)
  add_test(NAME package_deb
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${STARFISH_DPKG_DEB}
      -DCONFIG=$<CONFIG> -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(package_deb PROPERTIES RESOURCE_LOCK starfish_build_tree LABELS install)
endif()
