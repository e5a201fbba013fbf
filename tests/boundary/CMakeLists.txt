# Boundary probes: each is an EXCLUDE_FROM_ALL object library that gets a component's usage
# requirements through the same function the component uses (starfish_component_usage), and one
# generated source that includes a single header. A CTest test builds it with `cmake --build`:
#   pass probes must compile (so the probe set-up itself works: common, message types, own folder);
#   fail probes must fail, and for the right reason: the compiler must say that exact header was
#   not found, and the header must exist in the source tree.
set(STARFISH_PROBE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_probe.cmake)

# starfish_boundary_probe(NAME FOLDER pass|fail HEADER [LINKS ...])
function(starfish_boundary_probe name folder expect header)
  set(target starfish_probe_${name})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT
    "// Generated boundary probe (tests/boundary/CMakeLists.txt): a ${folder} source including one header.\n#include \"${header}\"\nint starfish_probe_${name}() { return 0; }\n")
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  starfish_component_usage(${target} ${folder} ${ARGN})
  add_test(NAME boundary_${name}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTARGET=${target}
      -DEXPECT=${expect} -DHEADER=${header} -DCONFIG=$<CONFIG> -P ${STARFISH_PROBE_SCRIPT})
  # Probes build in the shared build tree: one at a time, and not while it is being installed from.
  set_tests_properties(boundary_${name} PROPERTIES RESOURCE_LOCK starfish_build_tree LABELS boundary)
endfunction()

# What a component may include.
starfish_boundary_probe(captain_includes_common vehicle/captain pass "common/component.hpp")
starfish_boundary_probe(captain_includes_message_type vehicle/captain pass "starfish/nav_state_t.hpp")
starfish_boundary_probe(captain_includes_own_header vehicle/captain pass "vehicle/captain/captain.hpp")
starfish_boundary_probe(path_executor_includes_eigen_header vehicle/path_executor pass "control.hpp" Eigen3::Eigen)
# What it may not: another component's header, the simulator, the registry, a tool.
starfish_boundary_probe(captain_includes_navigator vehicle/captain fail "vehicle/navigator/navigator.hpp")
starfish_boundary_probe(task_planner_includes_path_executor vehicle/task_planner fail
  "vehicle/path_executor/path_executor_component.hpp")
starfish_boundary_probe(navigator_includes_sim vehicle/navigator fail "sim/sim_world.hpp")
starfish_boundary_probe(health_monitor_includes_registry vehicle/health_monitor fail "vehicle/components.hpp")
starfish_boundary_probe(sim_includes_captain sim fail "vehicle/captain/captain.hpp" Eigen3::Eigen PkgConfig::ODE)
starfish_boundary_probe(sim_includes_tool sim fail "tools/headless/headless_run.hpp" Eigen3::Eigen PkgConfig::ODE)

# A quoted include that climbs out with `..` would get round the include roots: none is allowed in
# common/, vehicle/ (components) or sim/.
add_test(NAME boundary_no_parent_relative_includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_relative_includes.cmake)
set_tests_properties(boundary_no_parent_relative_includes PROPERTIES LABELS boundary)
