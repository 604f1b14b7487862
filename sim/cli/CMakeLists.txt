# rg1, the command-line tool.
add_library(rg1_cli STATIC commands.cpp)
target_link_libraries(rg1_cli PUBLIC rg1_render rg1_golden rg1_compare rg1_scene
  PRIVATE rg1_options nlohmann_json::nlohmann_json)
add_executable(rg1 rg1.cpp)
target_link_libraries(rg1 PRIVATE rg1_cli rg1_options CLI11::CLI11 nlohmann_json::nlohmann_json)
