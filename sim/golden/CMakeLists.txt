# rg1_golden: the independent double-precision reference renderer (sim/golden/golden.h).
# It reads the scene, never the register stream, and shares no code with rtl_model/.
add_library(rg1_golden STATIC
  golden.cpp
  render_scene.cpp
  lighting.cpp
  fog.cpp
  clip.cpp
  samples.cpp
  setup.cpp
  raster.cpp
  depth.cpp
  color.cpp
  resolve.cpp)
target_include_directories(rg1_golden PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the sample loops run in bands of rows (sim/compare/parallel.h)
target_link_libraries(rg1_golden PUBLIC rg1_scene PkgConfig::GLM Threads::Threads PRIVATE rg1_options)
