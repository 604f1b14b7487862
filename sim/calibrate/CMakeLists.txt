# rg1_calibrate: fits the cost tables of the units with an RTL twin to the RTL (rg1 calibrate).
add_library(rg1_calibrate STATIC calibrate.cpp)
target_link_libraries(rg1_calibrate PUBLIC rg1_render rg1_scene nlohmann_json::nlohmann_json PRIVATE rg1_sc rg1_options)
