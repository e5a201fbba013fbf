# Helpers for the install and package tests.

# A fresh directory of its own under the system temporary directory, outside the source tree.
function(starfish_unique_temp_dir out tag)
  set(base "$ENV{TMPDIR}")
  if(NOT base)
    set(base /tmp)
  endif()
  string(RANDOM LENGTH 12 suffix)
  set(dir ${base}/starfish-${tag}-${suffix})
  if(EXISTS ${dir})
    message(FATAL_ERROR "${dir} exists already")
  endif()
  file(MAKE_DIRECTORY ${dir})
  set(${out} ${dir} PARENT_SCOPE)
endfunction()

# Fails when FILE (a binary) contains the text TEXT: `grep -c TEXT FILE` must say 0.
function(starfish_expect_no_text file text)
  string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" text_re "${text}")
  file(STRINGS ${file} hits REGEX "${text_re}")
  list(LENGTH hits n)
  if(NOT n EQUAL 0)
    message(FATAL_ERROR "${file} contains '${text}' ${n} time(s): ${hits}")
  endif()
  message(STATUS "${file} does not contain '${text}'")
endfunction()

# Runs a command, echoes its output, and returns its exit code and output.
function(starfish_run rc_var out_var workdir)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${workdir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "(in ${workdir}) ${shown} -> ${rc}\n${out}")
  set(${rc_var} ${rc} PARENT_SCOPE)
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# Flies the default mission with an installed `starfish` the way scripts/run-mission.sh does, from
# WORKDIR, with only the installed data: it must find its default configuration (which names the
# Task_Planner's chart) and the chart, and complete.
function(starfish_fly_installed prefix workdir)
  set(data ${prefix}/share/starfish)
  starfish_run(rc out ${workdir} ${CMAKE_COMMAND} -E env --unset=STARFISH_DATA_DIR
    ${prefix}/bin/starfish sim ${data}/missions/default.xml --mission 1 --chart ${data}/missions/charts/terrain-15m.grid
    --current 0.5@45 --max-time 4000)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "outcome: COMPLETED")
    message(FATAL_ERROR "the installed starfish sim did not complete the default mission (exit ${rc})")
  endif()
endfunction()
