# Registers each doctest test suite as its own CTest test, so ctest -j spreads them over cores.
# The suite is named after its file. A suite whose filter matches no test case fails, and one in
# which every test case skipped itself exits with 77, which CTest reports as skipped
# (tests/test_main.cpp).
function(starfish_add_doctests target)
  get_target_property(sources ${target} SOURCES)
  foreach(source ${sources})
    get_filename_component(suite ${source} NAME_WE)
    if(suite STREQUAL "test_main" OR suite STREQUAL "test_support")
      continue()
    endif()
    add_test(NAME ${suite} COMMAND ${target} --test-suite=${suite} --force-colors=false)
    set_tests_properties(${suite} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endfunction()
