# Unit and integration tests that need no SystemC kernel: one binary, each test its own CTest
# entry (gtest_discover_tests), so a failure names the test.
file(GLOB RG1_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rg1_unit_tests ${RG1_UNIT_TEST_SOURCES})
target_link_libraries(rg1_unit_tests PRIVATE rg1_options GTest::gtest GTest::gtest_main
  rg1_scene rg1_compare rg1_golden rg1_render rg1_driver rg1_core rg1_capture rg1_cli)
target_include_directories(rg1_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_unit_tests PRIVATE
  RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RG1_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(rg1_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The contract documents name the tests that hold each row; those tests must exist.


# Error exits of every rg1 subcommand (tests/cli, CliError.*).
add_subdirectory(cli)

# RTL units against their C++ cores (tests/rtl, Rtl.*).
add_subdirectory(rtl)

# The approx fidelity's tests (SystemC): their own binary, because libsystemc.so defines main()
# and calls sc_main (sc/sc_main.cpp runs the tests from there). Each test is its own process.
file(GLOB RG1_SC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sc/*.cpp)
add_executable(rg1_sc_tests ${RG1_SC_TEST_SOURCES})
target_link_libraries(rg1_sc_tests PRIVATE rg1_options GTest::gtest rg1_render rg1_cli rg1_sc rg1_driver rg1_scene
  nlohmann_json::nlohmann_json)
target_include_directories(rg1_sc_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rg1_sc_tests PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rg1_sc_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS sc ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# The contract documents name the tests that hold each row; those tests must exist.
add_test(NAME Contract.NamedTestsExist
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_contract.py
          ${PROJECT_SOURCE_DIR}/docs/arithmetic.md ${PROJECT_SOURCE_DIR}/docs/stability.md
          -- $<TARGET_FILE:rg1_unit_tests> $<TARGET_FILE:rg1_sc_tests> $<TARGET_FILE:rg1_rtl_tests>)
set_tests_properties(Contract.NamedTestsExist PROPERTIES ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
