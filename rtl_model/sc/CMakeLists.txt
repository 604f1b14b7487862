# The approx fidelity: SystemC/TLM-2.0 modules around the functional cores (docs/timing.md).
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc)

add_library(rg1_sc STATIC
  approx_chip.cpp chip_state.cpp command_unit.cpp cost_model.cpp host_cpu.cpp host_target.cpp
  kernel.cpp pipeline_stage.cpp sampler.cpp scanout.cpp timing_counters.cpp work_recorder.cpp)
target_link_libraries(rg1_sc PUBLIC rg1_core PkgConfig::SystemC PRIVATE rg1_options)
target_include_directories(rg1_sc PUBLIC ${PROJECT_SOURCE_DIR})
