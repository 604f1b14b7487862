# The SDRAM controller in plain C++: the cycle-exact reference of rtl/rg1_memctl.sv, the pin
# interface both implement, and a traffic driver (docs/rtl.md, "Memory controller").
add_library(rg1_mem STATIC sdram_controller.cpp traffic.cpp)
target_link_libraries(rg1_mem PRIVATE rg1_options)
target_include_directories(rg1_mem PUBLIC ${PROJECT_SOURCE_DIR})
