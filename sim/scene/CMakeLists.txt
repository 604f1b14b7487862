# Placeholder until the library has sources.
add_library(rg1_scene INTERFACE)
