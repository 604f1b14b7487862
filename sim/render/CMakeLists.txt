# Scene -> driver -> chip, in each fidelity.
# The scene player alone (scene to driver calls) needs no SystemC, so RTL and unit tests that
# drive a chip directly can link it without the kernel.
add_library(rg1_player STATIC scene_player.cpp)
target_link_libraries(rg1_player PUBLIC rg1_driver rg1_functional rg1_scene PkgConfig::GLM PRIVATE rg1_options)

add_library(rg1_render STATIC render.cpp render_approx.cpp rtl_units.cpp timing_report.cpp accuracy.cpp quality.cpp
  sweep.cpp csv_writer.cpp tunables.cpp chip_file.cpp pareto.cpp)
target_link_libraries(rg1_render PUBLIC rg1_player rg1_driver rg1_scene rg1_compare rg1_golden PkgConfig::GLM
  nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt rg1_core rg1_sc rg1_approx rg1_traces rg1_capture rg1_rtl_zunit rg1_rtl_color rg1_rtl_raster rg1_rtl_setup rg1_rtl_fog rg1_rtl_resolve rg1_rtl_memctl rg1_mem rg1_options)
# Named chip presets (rg1 render --chip NAME) are read from the project's chips/ folder.
target_compile_definitions(rg1_render PRIVATE RG1_CHIPS_DIR="${PROJECT_SOURCE_DIR}/chips")
if(RG1_CALLGRIND_RUN)
  target_compile_definitions(rg1_render PRIVATE RG1_CALLGRIND_RUN)
endif()

# The Pareto plot (rg1 sweep-merge --pareto), drawn by PLplot (Debian: libplplot-dev, installed
# by scripts/setup.sh); only the command-line tool links it.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
add_library(rg1_pareto_plot STATIC pareto_plot.cpp)
target_link_libraries(rg1_pareto_plot PUBLIC rg1_render PRIVATE PkgConfig::PLPLOT fmt::fmt)
