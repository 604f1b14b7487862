# RTL twins of the functional units (SystemVerilog), verilated to C++ and stepped in a loop by
# wrapper classes that implement the same interfaces as the C++ cores (docs/rtl.md).
find_package(verilator REQUIRED HINTS /usr/share/verilator)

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

set(RG1_RTL_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers.vlt)
# -O3 and fast X handling keep the models quick; --assert keeps the RTL's own checks live.
# -I: the RTL's own folder, for generated tables it includes (rg1_fog_table.svh).
set(RG1_RTL_VERILATE_ARGS -O3 --x-assign fast --x-initial fast --assert -I${CMAKE_CURRENT_SOURCE_DIR} ${RG1_RTL_WAIVERS})

# One RTL unit: its verilated model, its hand-written wrapper and its lint gate.
#   rg1_rtl_unit(NAME TOP top_module SV files... WRAPPER files... LINT test_name
#                [LINKS what the wrapper's interface needs; default rg1_core])
# The verilated model is generated code, so it is a library of its own with no project warning
# flags and SYSTEM include folders for whoever links it (Verilator's headers are not
# warning-clean). The wrapper is ours, so -Werror applies. The lint test runs
# `verilator --lint-only -Wall` with only the checked-in waivers and fails on any warning.
# SV lists packages first: Verilator reads files in order.
function(rg1_rtl_unit name)
  cmake_parse_arguments(U "" "TOP;LINT" "SV;WRAPPER;LINKS" ${ARGN})
  if(NOT U_LINKS)
    set(U_LINKS rg1_core)
  endif()
  add_library(rg1_rtl_${name}_model STATIC)
  string(REGEX REPLACE "^rg1_" "Vrg1_" prefix ${U_TOP})
  # FST tracing is always compiled in and off until a wrapper's trace_to() (rg1 render --wave).
  verilate(rg1_rtl_${name}_model TRACE_FST PREFIX ${prefix} TOP_MODULE ${U_TOP}
    SOURCES ${U_SV} VERILATOR_ARGS ${RG1_RTL_VERILATE_ARGS})
  set_target_properties(rg1_rtl_${name}_model PROPERTIES SYSTEM ON)
  # Verilator's trace code has UBSan findings of its own: its bundled FST writer (fstapi.c, lz4.c,
  # compiled by verilated_fst_c.cpp) and its trace buffer (verilated_trace*.h, inlined into the
  # generated Vrg1_*__Trace*.cpp) use misaligned pointers, shift negative values and form
  # pointers past a buffer. Under RG1_SANITIZE the generated model alone keeps UBSan's checks
  # recoverable, so tests/ubsan.supp can suppress those by file; with halt_on_error=1 every other
  # finding still stops the test, as -fno-sanitize-recover does everywhere else.
  if(RG1_SANITIZE)
    target_compile_options(rg1_rtl_${name}_model PRIVATE -fsanitize-recover=undefined)
  endif()

  add_library(rg1_rtl_${name} STATIC ${U_WRAPPER})
  target_link_libraries(rg1_rtl_${name} PUBLIC ${U_LINKS} PRIVATE rg1_rtl_${name}_model rg1_options)
  target_include_directories(rg1_rtl_${name} PUBLIC ${PROJECT_SOURCE_DIR})

  add_test(NAME ${U_LINT}
    COMMAND ${VERILATOR_BIN} --lint-only -Wall -I${CMAKE_CURRENT_SOURCE_DIR} ${RG1_RTL_WAIVERS} ${U_SV}
      --top-module ${U_TOP})
  set_tests_properties(${U_LINT} PROPERTIES LABELS rtl FAIL_REGULAR_EXPRESSION "%Warning|%Error")
endfunction()

set(RG1_RTL_REGS_PKG ${RG1_RTL_GEN_DIR}/rg1_regs_pkg.sv)

# The Z unit: depth test and write (rg1_zunit).
rg1_rtl_unit(zunit TOP rg1_zunit LINT Rtl.Lint WRAPPER zunit_rtl.cpp SV
  ${RG1_RTL_REGS_PKG}
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_zunit_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_zunit.sv)

# Colour write: fog blend, dither, packing (rg1_color).
rg1_rtl_unit(color TOP rg1_color LINT Rtl.LintColor WRAPPER color_rtl.cpp SV
  ${RG1_RTL_REGS_PKG}
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_color_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_color.sv)

# The interpolator: scan conversion and per-sample plane stepping, the twin of core::SpanWalker.
rg1_rtl_unit(raster TOP rg1_raster LINT Rtl.LintRaster WRAPPER raster_rtl.cpp SV
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_raster_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_raster_div.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_raster.sv)

# The SDRAM controller: arbitration, banks, open rows, bursts; cycle-exact with rtl_model/mem.
rg1_rtl_unit(memctl TOP rg1_memctl LINT Rtl.LintMemCtl WRAPPER memctl_rtl.cpp LINKS rg1_mem SV
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_memctl_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_memctl.sv)

# Triangle setup: area, cull, orientation, bounding box, edges, attribute planes and their
# iterative gradient dividers (rg1_setup, rg1_setup_div), the twin of core::setup_fixed.
rg1_rtl_unit(setup TOP rg1_setup LINT Rtl.LintSetup WRAPPER setup_rtl.cpp SV
  ${RG1_RTL_REGS_PKG}
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_setup_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_setup_div.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_setup.sv)
# The fog unit: per-vertex rounding, per-pixel divider, linear, exp and exp2 (rg1_fog).
rg1_rtl_unit(fog TOP rg1_fog LINT Rtl.LintFog WRAPPER fog_rtl.cpp SV
  ${RG1_RTL_REGS_PKG}
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_fog_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_fog.sv)
# The AA resolve: box and quincunx filters over the sample planes into the display buffer,
# with colour write's packing (rg1_resolve, rg1_color_pkg).
rg1_rtl_unit(resolve TOP rg1_resolve LINT Rtl.LintResolve WRAPPER resolve_rtl.cpp SV
  ${RG1_RTL_REGS_PKG}
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_color_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_resolve_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/rg1_resolve.sv)
