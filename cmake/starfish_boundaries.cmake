# Include roots the build enforces (issue 7: "Boundaries the build enforces").
#
# The source tree is never an include directory of `common` or of a component. Instead each gets
# a root in the build tree that holds links to just the folders it may see:
#   build/include_roots/common/common          -> common/   (PUBLIC root of starfish_common)
#   build/include_roots/<target>/<folder>      -> <folder>/ (PRIVATE root of one component)
# so in a component `#include "common/bus.hpp"` and `#include "vehicle/captain/captain.hpp"`
# (its own folder) resolve, but `#include "vehicle/navigator/navigator.hpp"` does not.
# Only the registry (vehicle/components.cpp), tools/, tests/ and bench/ link
# starfish_source_root, which puts the whole source tree on the include path.

set(STARFISH_INCLUDE_ROOTS ${PROJECT_BINARY_DIR}/include_roots)

# Makes ${STARFISH_INCLUDE_ROOTS}/<root>/<folder> a link to ${PROJECT_SOURCE_DIR}/<folder>.
function(starfish_include_root root folder)
  set(link ${STARFISH_INCLUDE_ROOTS}/${root}/${folder})
  get_filename_component(parent ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(IS_SYMLINK ${link})
    file(READ_SYMLINK ${link} current)
    if(current STREQUAL "${PROJECT_SOURCE_DIR}/${folder}")
      return()
    endif()
    file(REMOVE ${link})
  endif()
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${link} SYMBOLIC)
endfunction()

# What a component may see: its own folder, `common` (through starfish_common) and the message
# types. Shared by starfish_add_component and the boundary probes, so a probe gets exactly a
# component's usage requirements.
function(starfish_component_usage target folder)
  starfish_include_root(${target} ${folder})
  target_include_directories(${target} PRIVATE ${STARFISH_INCLUDE_ROOTS}/${target} ${PROJECT_SOURCE_DIR}/${folder})
  target_link_libraries(${target} PUBLIC starfish_common ${ARGN})
endfunction()

# starfish_add_component(TARGET FOLDER SOURCES... [LINKS extra...]): one static library per
# component folder (FOLDER is relative to the project root, e.g. vehicle/captain).
function(starfish_add_component target folder)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LINKS")
  add_library(${target} STATIC ${arg_UNPARSED_ARGUMENTS})
  starfish_component_usage(${target} ${folder} ${arg_LINKS})
endfunction()

# The whole source tree as an include root: for the registry, tools, tests and benchmarks only.
add_library(starfish_source_root INTERFACE)
target_include_directories(starfish_source_root INTERFACE ${PROJECT_SOURCE_DIR})
