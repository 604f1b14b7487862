# Scene -> driver -> chip, in each fidelity.
add_library(rg1_render STATIC scene_player.cpp render.cpp render_approx.cpp timing_report.cpp accuracy.cpp
  quality.cpp)
target_link_libraries(rg1_render PUBLIC rg1_driver rg1_scene rg1_compare rg1_golden PkgConfig::GLM
  nlohmann_json::nlohmann_json
  PRIVATE rg1_core rg1_sc rg1_traces rg1_capture rg1_options)
