# RTL twins of the functional units (SystemVerilog), verilated to C++ and stepped in a loop by
# wrapper classes that implement the same interfaces as the C++ cores (docs/rtl.md).
find_package(verilator REQUIRED HINTS /usr/share/verilator)

option(RG1_RTL_TRACE "Verilate the RTL with FST tracing (ZUnitRtl::trace_to)" OFF)

# verilate() runs Verilator at configure time to learn which C++ files it will generate, so the
# generated register package the RTL imports has to exist then, not only at build time. Same
# script, same spec as rtl_model/regs, into a folder of our own; a spec edit reconfigures.
set(RG1_RTL_SPEC ${PROJECT_SOURCE_DIR}/rtl_model/regs/rg1_regs.json)
set(RG1_RTL_GEN_SCRIPT ${PROJECT_SOURCE_DIR}/rtl_model/regs/gen_regs.py)
set(RG1_RTL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${RG1_RTL_GEN_SCRIPT} ${RG1_RTL_SPEC} --out ${RG1_RTL_GEN_DIR}
  RESULT_VARIABLE RG1_RTL_GEN_RC OUTPUT_QUIET)
if(RG1_RTL_GEN_RC)
  message(FATAL_ERROR "gen_regs.py failed (${RG1_RTL_GEN_RC}) generating the RTL register package")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${RG1_RTL_SPEC} ${RG1_RTL_GEN_SCRIPT})

# Packages first: Verilator reads files in order.
set(RG1_RTL_ZUNIT_SV
  ${RG1_RTL_GEN_DIR}/rg1_regs_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_zunit_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_zunit.sv)
set(RG1_RTL_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers.vlt)

# The verilated model: generated code, so its own library, no project warning flags, and its
# include folders marked SYSTEM for whoever links it (Verilator's headers are not warning-clean).
# -O3 and fast X handling keep the model quick; --assert keeps the RTL's own checks live.
add_library(rg1_rtl_zunit_model STATIC)
set(RG1_RTL_VERILATE_ARGS -O3 --x-assign fast --x-initial fast --assert ${RG1_RTL_WAIVERS})
if(RG1_RTL_TRACE)
  verilate(rg1_rtl_zunit_model TRACE_FST PREFIX Vrg1_zunit TOP_MODULE rg1_zunit
    SOURCES ${RG1_RTL_ZUNIT_SV} VERILATOR_ARGS ${RG1_RTL_VERILATE_ARGS})
else()
  verilate(rg1_rtl_zunit_model PREFIX Vrg1_zunit TOP_MODULE rg1_zunit
    SOURCES ${RG1_RTL_ZUNIT_SV} VERILATOR_ARGS ${RG1_RTL_VERILATE_ARGS})
endif()
set_target_properties(rg1_rtl_zunit_model PROPERTIES SYSTEM ON)

# The wrapper: hand-written, so the project's warnings-as-errors apply.
add_library(rg1_rtl_zunit STATIC zunit_rtl.cpp)
target_link_libraries(rg1_rtl_zunit PUBLIC rg1_core PRIVATE rg1_rtl_zunit_model rg1_options)
target_include_directories(rg1_rtl_zunit PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_rtl_zunit PRIVATE RG1_RTL_TRACE=$<BOOL:${RG1_RTL_TRACE}>)

# The SDRAM controller (rg1_memctl.sv): the same recipe, its own model library and wrapper.
set(RG1_RTL_MEMCTL_SV
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_memctl_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_memctl.sv)
add_library(rg1_rtl_memctl_model STATIC)
if(RG1_RTL_TRACE)
  verilate(rg1_rtl_memctl_model TRACE_FST PREFIX Vrg1_memctl TOP_MODULE rg1_memctl
    SOURCES ${RG1_RTL_MEMCTL_SV} VERILATOR_ARGS ${RG1_RTL_VERILATE_ARGS})
else()
  verilate(rg1_rtl_memctl_model PREFIX Vrg1_memctl TOP_MODULE rg1_memctl
    SOURCES ${RG1_RTL_MEMCTL_SV} VERILATOR_ARGS ${RG1_RTL_VERILATE_ARGS})
endif()
set_target_properties(rg1_rtl_memctl_model PROPERTIES SYSTEM ON)

add_library(rg1_rtl_memctl STATIC memctl_rtl.cpp)
target_link_libraries(rg1_rtl_memctl PUBLIC rg1_mem PRIVATE rg1_rtl_memctl_model rg1_options)
target_include_directories(rg1_rtl_memctl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_rtl_memctl PRIVATE RG1_RTL_TRACE=$<BOOL:${RG1_RTL_TRACE}>)

# Lint gate: -Wall, only the checked-in waivers; Verilator exits non-zero on any warning.
add_test(NAME Rtl.Lint
  COMMAND ${VERILATOR_BIN} --lint-only -Wall ${RG1_RTL_WAIVERS} ${RG1_RTL_ZUNIT_SV}
          --top-module rg1_zunit)
set_tests_properties(Rtl.Lint PROPERTIES LABELS rtl FAIL_REGULAR_EXPRESSION "%Warning|%Error")
add_test(NAME Rtl.LintMemCtl
  COMMAND ${VERILATOR_BIN} --lint-only -Wall ${RG1_RTL_WAIVERS} ${RG1_RTL_MEMCTL_SV}
          --top-module rg1_memctl)
set_tests_properties(Rtl.LintMemCtl PROPERTIES LABELS rtl FAIL_REGULAR_EXPRESSION "%Warning|%Error")
