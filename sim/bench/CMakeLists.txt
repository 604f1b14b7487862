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
add_test(NAME Bench.Smoke COMMAND rg1_bench --benchmark_min_time=0.01)
set_tests_properties(Bench.Smoke PROPERTIES TIMEOUT 120)

# The scaling table's script (scripts/bench-scaling.py, docs/benchmarks.md) on its two smallest
# points per family: the generated scenes load and every benchmark it reads reports.
add_test(NAME Bench.ScalingSmoke
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench-scaling.py $<TARGET_FILE:rg1_bench> --quick --repetitions 1)
set_tests_properties(Bench.ScalingSmoke PROPERTIES TIMEOUT 300 ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
