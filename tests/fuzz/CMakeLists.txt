# libFuzzer harnesses (docs/robustness.md): configured with -DRG1_FUZZ=ON and clang, which also
# builds every library with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists).
# scripts/fuzz.sh builds and runs them; the seed corpora live in corpus/<harness>/.
set(RG1_FUZZ_HARNESSES fuzz_scene_json fuzz_obj fuzz_capture fuzz_regstream fuzz_driver)
foreach(h ${RG1_FUZZ_HARNESSES})
  add_executable(${h} ${h}.cpp)
  target_include_directories(${h} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene_json PRIVATE rg1_scene)
target_compile_definitions(fuzz_scene_json PRIVATE RG1_FUZZ_OBJ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/fuzz_obj")
target_link_libraries(fuzz_obj PRIVATE rg1_scene)
target_link_libraries(fuzz_capture PRIVATE rg1_capture rg1_core)
target_link_libraries(fuzz_regstream PRIVATE rg1_core rg1_regs)
target_link_libraries(fuzz_driver PRIVATE rg1_driver rg1_core)
add_custom_target(rg1_fuzz DEPENDS ${RG1_FUZZ_HARNESSES})
