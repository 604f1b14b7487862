# Capture and replay of the host's register stream (.rg1cap).
add_library(rg1_capture STATIC capture.cpp trim_range.cpp)
target_include_directories(rg1_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rg1_capture PUBLIC rg1_driver rg1_regs nlohmann_json::nlohmann_json PRIVATE rg1_functional rg1_input rg1_options)
# The header records the rg1 that wrote the capture.
target_compile_definitions(rg1_capture PRIVATE RG1_VERSION="${PROJECT_VERSION}")
