# Boards: each chip with the bus the driver talks through (platform/board.h). rg1_functional
# needs no SystemC; rg1_approx brings the kernel, the timing model and the trace writer.
add_library(rg1_functional STATIC functional_board.cpp)
target_link_libraries(rg1_functional PUBLIC rg1_driver rg1_core PRIVATE rg1_options)
target_include_directories(rg1_functional PUBLIC ${PROJECT_SOURCE_DIR})

add_library(rg1_approx STATIC approx_board.cpp)
target_link_libraries(rg1_approx PUBLIC rg1_driver rg1_sc PRIVATE rg1_traces rg1_options)
target_include_directories(rg1_approx PUBLIC ${PROJECT_SOURCE_DIR})
