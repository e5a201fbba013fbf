# cpack -G DEB makes the Debian package; check its control fields and contents with dpkg-deb, and
# that its starfish binary does not contain the source path.
# -DBUILD_DIR -DSOURCE_DIR -DOUT -DCPACK -DDPKG_DEB [-DCONFIG]
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(config_args "")
if(CONFIG)
  set(config_args -C ${CONFIG})
endif()
starfish_run(rc out ${OUT} ${CPACK} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${OUT} ${config_args})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed")
endif()
file(GLOB debs ${OUT}/starfish-c2_*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one starfish-c2_*.deb in ${OUT}, found: ${debs}")
endif()
starfish_run(rc fields ${OUT} ${DPKG_DEB} --field ${debs} Package Version Architecture Maintainer Depends Description)
foreach(expected "Package: starfish-c2" "Version: [0-9]" "Maintainer: .+@" "Depends: .*liblcm1" "Depends: .*libode8"
    "Depends: .*libtinyxml2-9" "Depends: .*libspdlog" "Depends: .*libgeographiclib23" "Depends: .*zlib1g" "Depends: .*libqt5charts5" "Depends: .*libqt5widgets5" "Description: command and control")
  if(NOT fields MATCHES "${expected}")
    message(FATAL_ERROR "control fields do not match '${expected}'")
  endif()
endforeach()
starfish_run(rc contents ${OUT} ${DPKG_DEB} --contents ${debs})
foreach(f usr/bin/starfish usr/bin/starfish-console usr/share/starfish/vehicle/config/starfish.xml usr/share/starfish/missions/default.xml
    usr/share/starfish/missions/charts/terrain-15m.grid usr/include/starfish/nav_state_t.hpp
    usr/share/starfish/lcmtypes/nav_state_t.lcm)
  if(NOT contents MATCHES "\\./${f}\n")
    message(FATAL_ERROR "the package does not contain /${f}")
  endif()
endforeach()
starfish_run(rc out ${OUT} ${DPKG_DEB} --extract ${debs} ${OUT}/root)
starfish_expect_no_text(${OUT}/root/usr/bin/starfish "${SOURCE_DIR}")
# The packaged tree works where it lands (here extracted, not installed with dpkg).
starfish_fly_installed(${OUT}/root/usr ${OUT})
