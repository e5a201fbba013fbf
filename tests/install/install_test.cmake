# cmake --install into PREFIX (in the build tree), check the layout, fly the default mission with
# the installed binary from a directory outside the source tree, then again from a copy of the
# installed tree moved outside the build and source trees (so nothing can come from either), and
# check the binary does not contain the source path.
# -DBUILD_DIR -DSOURCE_DIR -DPREFIX -DCXX [-DCONFIG]
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
file(REMOVE_RECURSE ${PREFIX})
set(config_args "")
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
starfish_run(rc out ${BUILD_DIR} ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} ${config_args})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()

foreach(f bin/starfish bin/starfish-console share/starfish/vehicle/config/starfish.xml share/starfish/vehicle/config/starfish-sim.xml
    share/starfish/missions/default.xml share/starfish/missions/thesis-table-3-1.xml
    share/starfish/missions/scenarios/coastal.xml share/starfish/missions/charts/terrain-15m.grid
    share/starfish/lcmtypes/nav_state_t.lcm include/starfish/nav_state_t.hpp share/doc/starfish-c2/README.md)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Every message type is installed with its header.
file(GLOB lcm_sources ${SOURCE_DIR}/lcmtypes/*.lcm)
foreach(lcm ${lcm_sources})
  get_filename_component(type ${lcm} NAME_WE)
  if(NOT EXISTS ${PREFIX}/share/starfish/lcmtypes/${type}.lcm OR NOT EXISTS ${PREFIX}/include/starfish/${type}.hpp)
    message(FATAL_ERROR "message type ${type} is not installed with its header")
  endif()
endforeach()
if(EXISTS ${PREFIX}/bin/starfish-data-dir)
  message(FATAL_ERROR "the build tree's starfish-data-dir was installed")
endif()
starfish_expect_no_text(${PREFIX}/bin/starfish "${SOURCE_DIR}")

# The installed headers compile on their own.
starfish_unique_temp_dir(work install-test)
file(WRITE ${work}/uses_header.cpp "#include <starfish/nav_state_t.hpp>\nint main() { starfish::nav_state_t s{}; return s.getEncodedSize() > 0 ? 0 : 1; }\n")
starfish_run(rc out ${work} ${CXX} -std=c++20 -fsyntax-only -I${PREFIX}/include ${work}/uses_header.cpp)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed message headers do not compile")
endif()

starfish_fly_installed(${PREFIX} ${work})
# Relocated: the same tree copied outside the build and source trees.
file(COPY ${PREFIX}/ DESTINATION ${work}/relocated USE_SOURCE_PERMISSIONS)
starfish_fly_installed(${work}/relocated ${work})
file(REMOVE_RECURSE ${work})
