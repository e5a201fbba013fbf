cmake_minimum_required(VERSION 3.22)
project(starfish_c2 VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STARFISH_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
# LCM 1.3.1's generated code decodes a double through an int64_t pointer, which breaks C++'s
# aliasing rule: at -O2 GCC 12 then returned 0 for every double of a message value-initialised
# before its decode (docs/robustness.md, "LCM's doubles and the aliasing rule").
add_compile_options(-fno-strict-aliasing)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12's -Wrestrict misfires inside std::string at -O2 ("accessing 9223372036854775810 or more
  # bytes at offsets -4611686018427387902"; GCC bugs 105329 and 105651), which -Werror in CI makes fatal.
  add_compile_options(-Wno-restrict)
endif()
if(STARFISH_WERROR)
  add_compile_options(-Werror)
endif()
# The sanitizer build (scripts/sanitize.sh, docs/robustness.md): clang with ASan, UBSan and
# float-cast-overflow (a double out of an integer's range, which GCC's UBSan does not check), every
# finding fatal; the code is also instrumented for libFuzzer, whose targets (fuzz/) it builds.
option(STARFISH_SANITIZE "clang ASan+UBSan+float-cast-overflow build with the libFuzzer targets" OFF)
if(STARFISH_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STARFISH_SANITIZE needs clang (CXX=clang++): GCC has no float-cast-overflow check nor libFuzzer")
  endif()
  set(STARFISH_SANITIZERS address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=${STARFISH_SANITIZERS},fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${STARFISH_SANITIZERS})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(FindLcm)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(ZLIB REQUIRED)  # crc32(): the mission script's checksum (docs/acoustic.md, "Script check")
find_package(doctest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Threads REQUIRED)

enable_testing()
include(starfish_boundaries)

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(ccl)
add_subdirectory(acoustic)
add_subdirectory(operator)
add_subdirectory(vehicle)
add_subdirectory(sim)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(tests)
if(STARFISH_SANITIZE)
  add_subdirectory(fuzz)
endif()

include(starfish_install)
