# Unit and integration tests that need no SystemC kernel: one binary, each test its own CTest
# entry (gtest_discover_tests), so a failure names the test.
file(GLOB RG1_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rg1_unit_tests ${RG1_UNIT_TEST_SOURCES})
target_link_libraries(rg1_unit_tests PRIVATE rg1_options GTest::gtest GTest::gtest_main
  rg1_scene rg1_compare rg1_golden rg1_render rg1_pareto_plot rg1_driver rg1_functional rg1_core rg1_capture rg1_cli)
target_include_directories(rg1_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_unit_tests PRIVATE
  RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RG1_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(rg1_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The contract documents name the tests that hold each row; those tests must exist.


# Error exits of every rg1 subcommand (tests/cli, CliError.*).
add_subdirectory(cli)

# The HTML report in headless Chromium (tests/html, Html.*).
add_subdirectory(html)

# RTL units against their C++ cores (tests/rtl, Rtl.*).
add_subdirectory(rtl)

# The approx fidelity's tests (SystemC): their own binary, because libsystemc.so defines main()
# and calls sc_main (sc/sc_main.cpp runs the tests from there). Each test is its own process.
file(GLOB RG1_SC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sc/*.cpp)
add_executable(rg1_sc_tests ${RG1_SC_TEST_SOURCES})
target_link_libraries(rg1_sc_tests PRIVATE rg1_options GTest::gtest rg1_render rg1_cli rg1_sc rg1_approx rg1_functional rg1_rtl_zunit rg1_driver rg1_scene
  nlohmann_json::nlohmann_json)
target_include_directories(rg1_sc_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_sc_tests PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rg1_sc_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS sc ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# A sweep table read back by Python's csv module: every field equal to its point's JSON result.
add_test(NAME Sweep.CsvRoundTrip
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_csv_roundtrip.py $<TARGET_FILE:rg1>
          ${PROJECT_SOURCE_DIR}/scenes/aa_edges.json ${CMAKE_CURRENT_BINARY_DIR}/sweep_csv_roundtrip)
set_tests_properties(Sweep.CsvRoundTrip PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# Interrupted and resumed, and 4 shards, merge to the table of one uninterrupted process.
add_test(NAME Sweep.ResumeAndShards
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume_shards.py $<TARGET_FILE:rg1>
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_resume_shards ${PROJECT_SOURCE_DIR}/scenes/aa_edges.json
          ${PROJECT_SOURCE_DIR}/scenes/lights.json)
set_tests_properties(Sweep.ResumeAndShards PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# The Pareto plot PLplot draws: valid SVG showing every point of the front's table, the
# dominated ones faded.
add_test(NAME Sweep.ParetoPlot
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_pareto_plot.py $<TARGET_FILE:rg1>
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_pareto_plot ${PROJECT_SOURCE_DIR}/scenes/demo.json)
set_tests_properties(Sweep.ParetoPlot PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# The table of tunables in docs/exploration.md is the registry's (rg1 chip --markdown).
add_test(NAME Tunables.DocsUpToDate
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tunables_doc.py $<TARGET_FILE:rg1>
          ${PROJECT_SOURCE_DIR}/docs/exploration.md)

# The fog unit's exp2 table is described once, by its generator; the checked-in C++ and SV views
# must be what it writes.
add_test(NAME Fog.TableFilesMatchTheirGenerator
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/rtl_model/core/gen_fog_table.py --check
          --root ${PROJECT_SOURCE_DIR})

# The contract documents name the tests that hold each row; those tests must exist.
add_test(NAME Contract.NamedTestsExist
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_contract.py
          ${PROJECT_SOURCE_DIR}/docs/arithmetic.md ${PROJECT_SOURCE_DIR}/docs/stability.md
          -- $<TARGET_FILE:rg1_unit_tests> $<TARGET_FILE:rg1_sc_tests> $<TARGET_FILE:rg1_rtl_tests>)
set_tests_properties(Contract.NamedTestsExist PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# Exact timing baselines: every scene's cycles per unit in approx and rtl, checked in
# (tests/baselines/timing.json); scripts/update-baselines.sh rewrites them after a reviewed change.
add_test(NAME Baselines.TimingOfEveryScene
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/baselines/check_baselines.py
          --rg1 $<TARGET_FILE:rg1>)
set_tests_properties(Baselines.TimingOfEveryScene PROPERTIES LABELS sc)
