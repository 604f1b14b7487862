cmake_minimum_required(VERSION 3.25)
project(rg1 VERSION 0.1.0 LANGUAGES C CXX)

# RG-1: a cycle-approximate model of a late-1990s fixed-function graphics chip.
# The folders are the architecture: rtl_model/ (the chip), driver/ (register-level API),
# sim/ (scenes, golden model, comparison, the rg1 tool), traces/, tests/.

set(CMAKE_CXX_STANDARD 17)  # SystemC 2.3.4 on Debian is built for C++17 (docs/build.md)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Line tables are what backtraces, sanitizer reports and perf need; full debug information makes
# every compile about a quarter slower (docs/build.md). -DRG1_DEBUG_INFO=full for gdb's locals.
set(RG1_DEBUG_INFO lines CACHE STRING "Debug information in -g builds: lines (-g1) or full (-g)")
set_property(CACHE RG1_DEBUG_INFO PROPERTY STRINGS lines full)
if(RG1_DEBUG_INFO STREQUAL "lines")
  add_compile_options(-g1)  # after the build type's -g on the command line, so it wins
elseif(NOT RG1_DEBUG_INFO STREQUAL "full")
  message(FATAL_ERROR "RG1_DEBUG_INFO is lines or full, not '${RG1_DEBUG_INFO}'")
endif()

option(RG1_SANITIZE "Build with ASan + UBSan (+ float-cast-overflow)" OFF)
option(RG1_WERROR "Treat warnings in the project's own code as errors" ON)
option(RG1_BENCH "Build the benchmarks (needs libbenchmark-dev, libosmesa6-dev)" ON)
option(RG1_CALLGRIND_RUN "Mark each simulated run for valgrind --tool=callgrind --collect-atstart=no, which then counts the runs' instructions alone (needs valgrind's headers; docs/benchmarks.md)" OFF)
option(RG1_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
pkg_check_modules(GLM REQUIRED IMPORTED_TARGET glm)

# Flags every target of the project's own code gets. -ffp-contract=off keeps binary32
# expressions free of fused multiply-adds, so the cores are bit-exact by construction
# (docs/arithmetic.md, "Build rules").
add_library(rg1_options INTERFACE)
target_compile_options(rg1_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-fast-math)
if(RG1_WERROR)
  target_compile_options(rg1_options INTERFACE -Werror)
endif()
if(RG1_SANITIZE)
  set(RG1_SAN_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                    -fno-sanitize-recover=undefined,float-cast-overflow)
  add_compile_options(${RG1_SAN_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(RG1_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RG1_FUZZ needs clang: CC=clang CXX=clang++ cmake ... (scripts/fuzz.sh)")
  endif()
  # Coverage for the fuzzer in every library, and ASan + UBSan for what it finds.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Only what the harnesses link: no SystemC, Verilator or test framework to configure or build.
  add_subdirectory(rtl_model)    # the register map and the functional chip (rtl_model/CMakeLists.txt)
  add_subdirectory(driver)
  add_subdirectory(platform)     # the functional board the capture and driver harnesses run on
  add_subdirectory(sim/input)
  add_subdirectory(sim/scene)
  add_subdirectory(sim/capture)
  add_subdirectory(tests/fuzz)
  return()
endif()

enable_testing()
include(GoogleTest)

add_subdirectory(rtl_model)
add_subdirectory(driver)
add_subdirectory(platform)  # boards: each chip with the bus the driver talks through
add_subdirectory(sim)
add_subdirectory(traces)
add_subdirectory(tests)
include(cmake/install.cmake)  # the driver kit: cmake --install (docs/driver.md)
