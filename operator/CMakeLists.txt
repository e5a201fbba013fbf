# The operator's side of the acoustic link, without a user interface: the library the console
# (issue 12) and `starfish operator` are built on. Sees only the mothership's channels.
add_library(starfish_operator STATIC backend/command_queue.cpp backend/command_records.cpp backend/operator_clock.cpp
  backend/operator_link.cpp backend/script_check.cpp backend/vehicle_picture.cpp)
starfish_include_root(operator operator)
target_include_directories(starfish_operator PUBLIC ${STARFISH_INCLUDE_ROOTS}/operator)
target_link_libraries(starfish_operator PUBLIC starfish_ccl starfish_common)

# The operator's console (Qt5 Widgets, QtCharts for the plots): docs/console.md. Its drawing code
# (map_painter, time_chart) also draws `starfish report`'s figures.
find_package(Qt5 REQUIRED COMPONENTS Widgets Charts)
add_library(starfish_console STATIC
  console/command_rules.cpp console/console_history.cpp console/console_session.cpp console/map_painter.cpp
  console/map_widget.cpp console/status_panel.cpp console/time_chart.cpp console/plots_panel.cpp console/link_panel.cpp
  console/command_panel.cpp console/modify_dialog.cpp console/console_window.cpp)
set_target_properties(starfish_console PROPERTIES AUTOMOC ON)
target_link_libraries(starfish_console PUBLIC starfish_operator Qt5::Widgets Qt5::Charts)
