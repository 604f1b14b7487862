# The approx fidelity: SystemC/TLM-2.0 modules around the functional cores (docs/timing.md).
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc)

# The cost models and the work recorder need no kernel: their own library, so a tool without
# SystemC (rg1_memctl_calibrate, the RTL tests) can charge work the way approx does.
add_library(rg1_sc_costs STATIC cost_model.cpp work_recorder.cpp)
target_link_libraries(rg1_sc_costs PUBLIC rg1_core rg1_mem PRIVATE rg1_options)
target_include_directories(rg1_sc_costs PUBLIC ${PROJECT_SOURCE_DIR})

add_library(rg1_sc STATIC
  approx_chip.cpp chip_state.cpp command_unit.cpp host_cpu.cpp host_target.cpp
  kernel.cpp memory_controller.cpp pipeline_stage.cpp sampler.cpp scanout.cpp timing_counters.cpp)
target_link_libraries(rg1_sc PUBLIC rg1_core rg1_sc_costs PkgConfig::SystemC PRIVATE rg1_options)
target_include_directories(rg1_sc PUBLIC ${PROJECT_SOURCE_DIR})
