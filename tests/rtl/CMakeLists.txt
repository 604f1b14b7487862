# RTL against the C++ cores (Rtl.*): plain C++ loops around verilated models, no SystemC kernel.
add_executable(rg1_rtl_tests test_zunit_rtl.cpp)
target_link_libraries(rg1_rtl_tests PRIVATE rg1_options GTest::gtest GTest::gtest_main
  rg1_rtl_zunit rg1_core)
gtest_discover_tests(rg1_rtl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl)

# Model speed and cycles per sample: run by hand, quoted in docs/rtl.md.
add_executable(rg1_rtl_bench bench_zunit_rtl.cpp)
target_link_libraries(rg1_rtl_bench PRIVATE rg1_options rg1_rtl_zunit)
