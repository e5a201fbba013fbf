# The CCL codec (../shared/ccl/CCL.md, the WHOI Micro-Modem's Compact Control Language with the
# STARFISH messages): 32-byte frames to and from plain values. No LCM and no bus inside, so the
# vehicle, the operator side and the fuzz targets share it.
add_library(starfish_ccl STATIC command.cpp fields.cpp frame.cpp json.cpp reports.cpp state.cpp script_report.cpp status.cpp text_and_path.cpp)
starfish_include_root(ccl ccl)
target_include_directories(starfish_ccl PUBLIC ${STARFISH_INCLUDE_ROOTS}/ccl)
target_link_libraries(starfish_ccl PUBLIC nlohmann_json::nlohmann_json)
