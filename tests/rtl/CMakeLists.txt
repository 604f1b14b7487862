# RTL against the C++ cores (Rtl.*): plain C++ loops around verilated models, no SystemC kernel.

# The approx model's memory charge against the SDRAM controller RTL on real scene traffic
# (docs/rtl.md, "Memory controller"): rg1_memctl_calibrate scenes/demo.json
add_library(rg1_memctl_calibration STATIC memctl_calibration.cpp)
target_link_libraries(rg1_memctl_calibration PUBLIC rg1_mem rg1_scene PRIVATE rg1_options rg1_sc_costs rg1_player
  rg1_driver rg1_core)
target_include_directories(rg1_memctl_calibration PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(rg1_memctl_calibrate calibrate_memctl.cpp)
target_link_libraries(rg1_memctl_calibrate PRIVATE rg1_options rg1_memctl_calibration rg1_rtl_memctl rg1_scene)

add_executable(rg1_rtl_tests test_zunit_rtl.cpp test_chip_with_rtl_zunit.cpp test_chip_with_rtl_raster.cpp test_color_rtl.cpp
  test_raster_rtl.cpp test_memctl_rtl.cpp test_setup_rtl.cpp test_chip_with_rtl_setup.cpp test_fog_rtl.cpp
  test_resolve_rtl.cpp test_chip_with_rtl_resolve.cpp)
target_link_libraries(rg1_rtl_tests PRIVATE rg1_options GTest::gtest GTest::gtest_main
  rg1_rtl_zunit rg1_rtl_color rg1_rtl_raster rg1_rtl_memctl rg1_rtl_setup rg1_rtl_fog rg1_rtl_resolve rg1_mem rg1_memctl_calibration
  rg1_sc_costs rg1_core rg1_player rg1_scene rg1_driver)
target_include_directories(rg1_rtl_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_rtl_tests PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rg1_rtl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl)

# Model speed and cycles per sample: run by hand, quoted in docs/rtl.md.
add_executable(rg1_rtl_bench bench_zunit_rtl.cpp)
target_link_libraries(rg1_rtl_bench PRIVATE rg1_options rg1_rtl_zunit)
add_executable(rg1_rtl_color_bench bench_color_rtl.cpp)
target_link_libraries(rg1_rtl_color_bench PRIVATE rg1_options rg1_rtl_color)
add_executable(rg1_rtl_fog_bench bench_fog_rtl.cpp)
target_link_libraries(rg1_rtl_fog_bench PRIVATE rg1_options rg1_rtl_fog)
add_executable(rg1_rtl_raster_bench bench_raster_rtl.cpp)
target_link_libraries(rg1_rtl_raster_bench PRIVATE rg1_options rg1_rtl_raster)
add_executable(rg1_rtl_setup_bench bench_setup_rtl.cpp)
target_link_libraries(rg1_rtl_setup_bench PRIVATE rg1_options rg1_rtl_setup rg1_sc_costs)
add_executable(rg1_rtl_resolve_bench bench_resolve_rtl.cpp)
target_link_libraries(rg1_rtl_resolve_bench PRIVATE rg1_options rg1_rtl_resolve)

# SDRAM controller model speed, RTL and C++ reference: run by hand, quoted in docs/rtl.md.
add_executable(rg1_memctl_bench bench_memctl_rtl.cpp)
target_link_libraries(rg1_memctl_bench PRIVATE rg1_options rg1_rtl_memctl rg1_mem)

# Every unit benchmark once on a small count, so CI sees each one build and run (their figures
# come from the full counts, run by hand: docs/rtl.md).
foreach(bench_and_count
    "rg1_rtl_bench;20000" "rg1_rtl_color_bench;20000" "rg1_rtl_fog_bench;20000" "rg1_rtl_raster_bench;5"
    "rg1_rtl_setup_bench;2000" "rg1_rtl_resolve_bench;1" "rg1_memctl_bench;20000")
  list(GET bench_and_count 0 bench)
  list(GET bench_and_count 1 count)
  add_test(NAME Bench.${bench}_Smoke COMMAND ${bench} ${count})
endforeach()
