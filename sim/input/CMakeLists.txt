# rg1_input: the limits of every input (limits.h) and the bounded file reader all readers share.
add_library(rg1_input STATIC input_file.cpp)
target_include_directories(rg1_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rg1_input PUBLIC rg1_regs PRIVATE rg1_options)
