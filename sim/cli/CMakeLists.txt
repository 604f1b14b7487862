# rg1, the command-line tool: one file per subcommand (subcommand.h).
add_library(rg1_cli STATIC render_command.cpp compare_command.cpp golden_command.cpp
  capture_command.cpp quality_command.cpp diff_command.cpp
  sweep_command.cpp chip_options.cpp trace_command.cpp calibrate_command.cpp)
target_link_libraries(rg1_cli PUBLIC rg1_render rg1_report rg1_calibrate rg1_golden rg1_compare rg1_scene rg1_capture rg1_core rg1_rtl_zunit CLI11::CLI11
  rg1_traces PRIVATE rg1_pareto_plot rg1_options nlohmann_json::nlohmann_json fmt::fmt ZLIB::ZLIB)
target_compile_definitions(rg1_cli PRIVATE RG1_VERSION="${PROJECT_VERSION}")
add_executable(rg1 rg1.cpp)
target_link_libraries(rg1 PRIVATE rg1_cli rg1_options)
