# Generates the C++ headers of every message type; each header is a declared output,
# so a type that lcm-gen failed to write fails the build.
file(GLOB STARFISH_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(generated_headers "")
foreach(lcm_file ${STARFISH_LCM_FILES})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND generated_headers ${generated_dir}/starfish/${type_name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${generated_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${generated_dir} ${STARFISH_LCM_FILES}
  DEPENDS ${STARFISH_LCM_FILES}
  COMMENT "lcm-gen: ${CMAKE_CURRENT_SOURCE_DIR}"
  VERBATIM)
add_custom_target(starfish_lcmtypes_gen DEPENDS ${generated_headers})
add_library(starfish_lcmtypes INTERFACE)
add_dependencies(starfish_lcmtypes starfish_lcmtypes_gen)
target_include_directories(starfish_lcmtypes SYSTEM INTERFACE ${generated_dir})
target_link_libraries(starfish_lcmtypes INTERFACE lcm::lcm)

# Installed: the message definitions and their C++ headers (<starfish/x_t.hpp>, as in the build).
install(FILES ${STARFISH_LCM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/starfish/lcmtypes)
install(FILES ${generated_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/starfish)
