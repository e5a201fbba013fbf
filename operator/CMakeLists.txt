# The operator's side of the acoustic link, without a user interface: the library the console
# (issue 12) and `starfish operator` are built on. Sees only the mothership's channels.
add_library(starfish_operator STATIC backend/command_queue.cpp backend/command_records.cpp backend/operator_link.cpp
  backend/script_check.cpp backend/vehicle_picture.cpp)
starfish_include_root(operator operator)
target_include_directories(starfish_operator PUBLIC ${STARFISH_INCLUDE_ROOTS}/operator)
target_link_libraries(starfish_operator PUBLIC starfish_ccl starfish_common)
