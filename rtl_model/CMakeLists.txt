add_subdirectory(regs)
add_library(rg1_core INTERFACE)
