# The register-level driver: typed writes from the generated header, shadowed state, FIFO flow
# control, video-memory allocation. It knows the bus (Mmio), never the chip's internals.
add_library(rg1_driver STATIC device.cpp mmio.cpp registers.cpp validator.cpp)
target_link_libraries(rg1_driver PUBLIC rg1_regs PRIVATE rg1_options)
