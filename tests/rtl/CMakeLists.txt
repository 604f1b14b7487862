# RTL against the C++ cores (Rtl.*): plain C++ loops around verilated models, no SystemC kernel.
add_executable(rg1_rtl_tests test_zunit_rtl.cpp test_chip_with_rtl_zunit.cpp test_color_rtl.cpp)
target_link_libraries(rg1_rtl_tests PRIVATE rg1_options GTest::gtest GTest::gtest_main
  rg1_rtl_zunit rg1_rtl_color rg1_core rg1_player rg1_scene rg1_driver)
target_include_directories(rg1_rtl_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_rtl_tests PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rg1_rtl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl)

# Model speed and cycles per sample: run by hand, quoted in docs/rtl.md.
add_executable(rg1_rtl_bench bench_zunit_rtl.cpp)
target_link_libraries(rg1_rtl_bench PRIVATE rg1_options rg1_rtl_zunit)
add_executable(rg1_rtl_color_bench bench_color_rtl.cpp)
target_link_libraries(rg1_rtl_color_bench PRIVATE rg1_options rg1_rtl_color)
