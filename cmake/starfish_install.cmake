# Install rules and the Debian package (README.md, "Install and package").
#
# Layout under the prefix (the .deb uses /usr):
#   bin/starfish
#   share/starfish/vehicle/config/*.xml     default vehicle configurations (they name ../../missions/...)
#   share/starfish/operator/config/*.xml    the mothership's configuration (it names ../../missions/...)
#   share/starfish/missions/                mission scripts, scenarios/ and charts/
#   share/starfish/lcmtypes/*.lcm           the message types
#   include/starfish/*.hpp                  their generated C++ headers
#   share/doc/starfish-c2/README.md
# `starfish` finds share/starfish from its own location at run time (tools/starfish/data_dir.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/vehicle/config DESTINATION ${CMAKE_INSTALL_DATADIR}/starfish/vehicle
  FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/operator/config DESTINATION ${CMAKE_INSTALL_DATADIR}/starfish/operator
  FILES_MATCHING PATTERN "*.xml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/missions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/starfish/missions
  FILES_MATCHING PATTERN "*.xml" PATTERN "*.grid")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/starfish-c2)

set(CPACK_PACKAGE_NAME starfish-c2)
set(CPACK_PACKAGE_VENDOR "Starfish C2 project")
set(CPACK_PACKAGE_CONTACT "Starfish C2 maintainers <starfish-c2@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "command and control for small modular AUVs, with its simulator")
set(CPACK_PACKAGE_DESCRIPTION
  "Starfish C2 is a hybrid, three-level command-and-control stack for small modular AUVs on LCM, \
after the STARFISH AUV's C2 thesis. The starfish command runs the C2 components as threads or \
processes, checks mission scripts, and flies whole missions headless in its ODE simulator. \
The package holds the starfish command, default vehicle configurations, mission scripts, charts, \
and the LCM message types with their generated C++ headers.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/starfish-c2")
# What the binary links, as dpkg-shlibdeps gives it on Debian 12 (bookworm).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libc6 (>= 2.35), libfmt9 (>= 9.1.0+ds1), libgcc-s1 (>= 3.0), libgeographiclib23 (>= 1.40), liblcm1, \
libode8 (>= 2:0.16.2), libqt5charts5 (>= 5.15), libqt5core5a (>= 5.15), libqt5gui5 (>= 5.15), libqt5widgets5 (>= 5.15), \
libspdlog1.10-fmt9, libstdc++6 (>= 11), libtinyxml2-9 (>= 8.0.0), zlib1g (>= 1:1.1.4)")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "liblcm-bin")
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES "/build/;/\\\\.git/")
include(CPack)
