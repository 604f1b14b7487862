# rg1_bench: the functional chip against Mesa's llvmpipe (OSMesa) on the same scene, plus
# micro-benchmarks of the chip's cores (docs/benchmarks.md).
find_package(benchmark REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The GL side alone links OSMesa, which carries its own GL entry points; libGL (glvnd) must
# not come in as well, or the gl* symbols would resolve to a dispatcher with no context.
add_library(rg1_gl_reference STATIC gl_reference.cpp)
target_link_libraries(rg1_gl_reference PUBLIC rg1_scene rg1_compare PRIVATE rg1_player PkgConfig::OSMESA PkgConfig::GLM rg1_options)

add_executable(rg1_bench rg1_bench.cpp prototypes.cpp)
target_compile_definitions(rg1_bench PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rg1_bench PRIVATE rg1_gl_reference rg1_render rg1_functional rg1_core benchmark::benchmark rg1_options)

# A short run of every benchmark, so that a broken OSMesa setup, a prototype that no longer
# matches the chip or a crash shows in the test suite; the figures themselves are not judged.
# The memory benchmarks' few frames only show that they run (their figure needs more frames).
add_test(NAME Bench.Smoke COMMAND rg1_bench --benchmark_min_time=0.01 --memory-frames=8)
set_tests_properties(Bench.Smoke PROPERTIES TIMEOUT 120)

# The scaling table's script (scripts/bench-scaling.py, docs/benchmarks.md) on its two smallest
# points per family: the generated scenes load and every benchmark it reads reports.
add_test(NAME Bench.ScalingSmoke
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench-scaling.py $<TARGET_FILE:rg1_bench> --quick --repetitions 1)
set_tests_properties(Bench.ScalingSmoke PROPERTIES TIMEOUT 300 ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# rg1_feature_bench (feature_off.cpp): a feature the scene leaves off, timed against the same
# chip with the feature compiled out (rtl_model/core/features.h). The functional chip is built
# once more per feature from rg1_core's own source list, with RG1_WITHOUT_<FEATURE> defined and
# the namespace rg1 renamed by the preprocessor, so every build links into one binary without
# a clash and the benchmark can interleave them frame by frame. `copy` is one more build with
# every feature in: the product against a second copy of itself, the floor of what the
# comparison can resolve (code placement alone moves a copy's speed by a few per cent).
# Five more builds of the chip buy nothing under the sanitizers (the plain suite runs the bench
# and its image check), so a sanitizer build leaves them out.
if(NOT RG1_SANITIZE)
function(rg1_absolute_sources out target)
  get_target_property(srcs ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  set(abs)
  foreach(s IN LISTS srcs)
    if(IS_ABSOLUTE "${s}")
      list(APPEND abs "${s}")
    else()
      list(APPEND abs "${dir}/${s}")
    endif()
  endforeach()
  set(${out} ${abs} PARENT_SCOPE)
endfunction()
rg1_absolute_sources(RG1_CORE_SOURCES rg1_core)
rg1_absolute_sources(RG1_REGS_SOURCES rg1_regs)
set(RG1_FEATURE_BUILDS)
foreach(feature fog aa lighting specular copy)
  string(TOUPPER ${feature} FEATURE)
  if(feature STREQUAL copy)
    set(variant product_copy)
    set(switch)
  else()
    set(variant without_${feature})
    set(switch RG1_WITHOUT_${FEATURE})
  endif()
  set(lib rg1_chip_${variant})
  add_library(${lib} STATIC ${RG1_CORE_SOURCES} ${RG1_REGS_SOURCES}
    ${PROJECT_SOURCE_DIR}/platform/functional_board.cpp ${PROJECT_SOURCE_DIR}/driver/mmio.cpp feature_replay.cpp)
  target_compile_definitions(${lib} PRIVATE rg1=rg1_${variant} ${switch} RG1BENCH_VARIANT=${variant})
  target_include_directories(${lib} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/gen)
  add_dependencies(${lib} rg1_regs_gen)
  target_link_libraries(${lib} PRIVATE rg1_options)
  list(APPEND RG1_FEATURE_BUILDS ${lib})
endforeach()

add_executable(rg1_feature_bench feature_off.cpp feature_replay.cpp)
target_compile_definitions(rg1_feature_bench PRIVATE RG1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rg1_feature_bench PRIVATE ${RG1_FEATURE_BUILDS} rg1_player rg1_functional rg1_driver rg1_scene
  rg1_core benchmark::benchmark rg1_options)
add_test(NAME Bench.FeatureOffSmoke COMMAND rg1_feature_bench --benchmark_min_time=0.01)
set_tests_properties(Bench.FeatureOffSmoke PROPERTIES TIMEOUT 120)
endif()
