# The chip: register map (regs/), bit-accurate functional cores (core/, no SystemC), the command
# processor and host interface that tie them to the registers (chip/).
add_subdirectory(regs)

add_library(rg1_core STATIC
  core/fmath.cpp core/tnl.cpp core/tnl_lanes.cpp core/clip.cpp core/setup.cpp core/raster.cpp
  core/pixel_pipe.cpp core/span_kernel.cpp core/samples.cpp core/fog.cpp core/resolve_unit.cpp core/color_tables.cpp
  chip/host_if.cpp chip/command_processor.cpp chip/functional_chip.cpp)
target_link_libraries(rg1_core PUBLIC rg1_regs PRIVATE rg1_options)
# The resolve's row loops (sums, filter, packing over uint16 arrays) are written for the
# vectoriser; at -O2 GCC's "very cheap" cost model leaves them scalar, so this file asks for the
# dynamic one (integer arithmetic only: nothing changes but the instructions).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(core/resolve_unit.cpp PROPERTIES COMPILE_OPTIONS "-ftree-vectorize;-fvect-cost-model=dynamic")
endif()

if(RG1_FUZZ)
  return()  # the fuzz build (tests/fuzz) needs neither the SystemC model nor the RTL
endif()

# The approx fidelity: SystemC modules around the cores (sc/, docs/timing.md).
add_subdirectory(sc)

# The SDRAM controller's C++ reference model (mem/, docs/rtl.md).
add_subdirectory(mem)

# RTL twins of the cores, verilated (rtl/, docs/rtl.md).
add_subdirectory(rtl)
