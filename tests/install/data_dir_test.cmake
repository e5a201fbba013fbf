# The data directory lookup order (tools/starfish/data_dir.hpp), shown on a copy of the build's
# binary alone in a temporary directory: with nothing to find, `starfish sim` says so and exits 2;
# with $STARFISH_DATA_DIR set it uses that directory.
# -DBINARY -DSOURCE_DIR
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
starfish_unique_temp_dir(work data-dir-test)
file(COPY ${BINARY} DESTINATION ${work}/bin USE_SOURCE_PERMISSIONS)
get_filename_component(name ${BINARY} NAME)
set(copy ${work}/bin/${name})
set(mission ${SOURCE_DIR}/missions/default.xml)

starfish_run(rc out ${work} ${CMAKE_COMMAND} -E env --unset=STARFISH_DATA_DIR ${copy} sim ${mission} --max-time 30)
if(NOT rc EQUAL 2 OR NOT out MATCHES "no default vehicle configuration: no data directory found")
  message(FATAL_ERROR "without a data directory starfish sim should exit 2 and say so")
endif()

# An explicit --config still works without a data directory.
starfish_run(rc out ${work} ${CMAKE_COMMAND} -E env --unset=STARFISH_DATA_DIR ${copy} sim ${mission}
  --config ${SOURCE_DIR}/vehicle/config/starfish.xml --max-time 30)
if(NOT rc EQUAL 1 OR NOT out MATCHES "outcome: TIMEOUT")
  message(FATAL_ERROR "with --config starfish sim should run (to the 30 s limit)")
endif()

starfish_run(rc out ${work} ${CMAKE_COMMAND} -E env STARFISH_DATA_DIR=${SOURCE_DIR} ${copy} sim ${mission} --max-time 30)
if(NOT rc EQUAL 1 OR NOT out MATCHES "outcome: TIMEOUT")
  message(FATAL_ERROR "with STARFISH_DATA_DIR set starfish sim should find its configuration and run")
endif()
file(REMOVE_RECURSE ${work})
